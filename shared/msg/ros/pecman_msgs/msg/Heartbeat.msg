# Liveness of the central server or of one robot. Receivers time out on silence.
uint8 STATE_OK=0
uint8 STATE_DEGRADED=1
uint8 STATE_ESTOP=2
uint8 STATE_SHUTTING_DOWN=3

std_msgs/Header header
string sender                    # "central" or a robot name
uint64 seq                       # +1 per heartbeat of this sender
uint8 state
