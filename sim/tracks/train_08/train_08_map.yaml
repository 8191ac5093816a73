image: train_08_map.png
resolution: 0.05
origin: [-14.950000000000001, -11.200000000000001, 0.0]
negate: 0
occupied_thresh: 0.45
free_thresh: 0.196
