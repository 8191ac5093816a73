image: train_04_map.png
resolution: 0.05
origin: [-15.25, -14.200000000000001, 0.0]
negate: 0
occupied_thresh: 0.45
free_thresh: 0.196
