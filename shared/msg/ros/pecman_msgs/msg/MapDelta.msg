# Walls newly discovered in one robot's map (not yet in the shared wall map).
std_msgs/Header header           # frame_id: shared map frame
string source_robot              # robot whose map produced the walls
uint64 seq                       # increases by 1 per delta of source_robot
Wall[] walls
