# Latched e-stop state of one robot. reasons is a bitmask of the REASON_* bits.
uint32 REASON_EXTERNAL=1
uint32 REASON_HEARTBEAT_TIMEOUT=2
uint32 REASON_PLAN_TIMEOUT=4
uint32 REASON_OBSTACLE=8
uint32 REASON_MOTOR_FAULT=16
uint32 REASON_CAN_BUS_OFF=32

std_msgs/Header header
bool active                      # e-stop engaged (latched until cleared)
uint32 reasons
string reason                    # human-readable detail
