image: garbage.pgm
resolution: 0.05
origin: [0.0, 0.0, 0.0]
occupied_tresh: 0.65   # typo of occupied_thresh
