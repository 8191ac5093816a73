image: train_06_map.png
resolution: 0.05
origin: [-15.4, -16.45, 0.0]
negate: 0
occupied_thresh: 0.45
free_thresh: 0.196
