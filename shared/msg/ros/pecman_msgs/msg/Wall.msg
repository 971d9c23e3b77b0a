# One wall segment (x1, y1) - (x2, y2) in the map frame [m].
float64 x1
float64 y1
float64 x2
float64 y2
