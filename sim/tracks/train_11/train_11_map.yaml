image: train_11_map.png
resolution: 0.05
origin: [-11.65, -12.600000000000001, 0.0]
negate: 0
occupied_thresh: 0.45
free_thresh: 0.196
