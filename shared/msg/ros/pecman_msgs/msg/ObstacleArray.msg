# Tracked dynamic obstacles of one robot (or the fused fleet view).
std_msgs/Header header           # frame_id: map frame, stamp: detection time
Obstacle[] obstacles
