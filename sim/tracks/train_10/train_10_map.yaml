image: train_10_map.png
resolution: 0.05
origin: [-19.1, -10.05, 0.0]
negate: 0
occupied_thresh: 0.45
free_thresh: 0.196
