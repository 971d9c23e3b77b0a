# One tracked dynamic obstacle (pedestrian, other robot) in the map frame.
# Must match pecman_msgs::msg::dds_::Obstacle_ in shared/msg/idl/pecman_msgs.idl.
uint32 id                        # track id, stable while the track lives
geometry_msgs/Point position     # [m], z unused (0)
geometry_msgs/Vector3 velocity   # [m/s], z unused (0)
float64 radius                   # [m]
