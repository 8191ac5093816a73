image: train_09_map.png
resolution: 0.05
origin: [-17.45, -16.75, 0.0]
negate: 0
occupied_thresh: 0.45
free_thresh: 0.196
