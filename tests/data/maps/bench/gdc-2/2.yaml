image: 2.pgm
resolution: 0.050000
origin: [-53.95, -29.15, 0.000000]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
