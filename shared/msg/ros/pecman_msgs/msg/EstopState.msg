# Latched e-stop state of one robot. reasons is a bitmask of the REASON_* bits
# (equal to pecman::onboard::EStopReason).
uint32 REASON_PLAN_STALE=1       # no plan within plan_timeout (only while following)
uint32 REASON_CENTRAL_LOST=2     # central heartbeat older than central_timeout
uint32 REASON_POSE_STALE=4       # no pose within pose_timeout
uint32 REASON_OBSTACLE_IN_ZONE=8 # a tracked obstacle inside the stop zone
uint32 REASON_SCAN_IN_ZONE=16    # scan points inside the stop zone
uint32 REASON_MOTOR_LOST=32      # motor-controller heartbeat missing
uint32 REASON_MOTOR_FAULT=64     # motor controller reports a fault
uint32 REASON_BUS_DOWN=128       # CAN interface down or unusable
uint32 REASON_BUS_OFF=256        # CAN controller bus-off
uint32 REASON_EXTERNAL=512       # external e-stop (topic, button, CAN EStop frame)

std_msgs/Header header
bool active                      # e-stop engaged (latched until cleared)
uint32 reasons
string reason                    # human-readable detail
