image: eng8-1f-0.05.pgm
resolution: 0.050
origin: [-13.0000, -48.5000, 0.0000]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.192
