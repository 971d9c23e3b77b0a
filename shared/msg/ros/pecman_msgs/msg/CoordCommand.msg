# What the corridor coordinator (King / flee / push) asks one robot to do.
# mode values equal pecman::core::CoordMode.
uint8 FOLLOW=0                   # follow the planner's path
uint8 KING=1                     # this robot is the King; follow the path ignoring other robots
uint8 FLEE=2                     # drive straight to target (out of the King's way)
uint8 PUSHED=3                   # being pushed back along the King's heading to target
uint8 HOLD=4                     # stand still

std_msgs/Header header           # frame_id: map frame of target
string robot                     # robot name, e.g. "robot1"
uint8 mode
geometry_msgs/Point target       # [m], used by FLEE and PUSHED
float64 max_speed                # [m/s], 0 = the robot's own limit
int32 king                       # index of the current King robot, -1 if none
