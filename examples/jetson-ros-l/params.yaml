# tinylidar-ros parameters, in the ROS 2 parameter-file layout: `tinylidar-ros ros2 --params-file
# params.yaml`. Every key is optional (the values below are the defaults, but for the output maps,
# which default to the model's own) and is also a command-line option (`--speed-max-mps 3.0`),
# which wins over the file.
tinylidar_ros:
  ros__parameters:
    scan_topic: /scan
    drive_topic: /drive
    drive_frame_id: base_link
    # Commands are clamped to these.
    speed_min_mps: 0.0
    speed_max_mps: 8.0
    steering_limit_rad: 0.4189
    # Without a valid scan for this long: neutral commands (steering 0, speed 0) every
    # fail_safe_period_ms until scans come back.
    scan_timeout_ms: 200
    fail_safe_period_ms: 25
    # Scans waiting beyond this many are dropped, oldest first.
    queue_depth: 4
    log_period_ms: 1000
