# pecman-onboard (onboard/app): yaml-cpp for the config loader, Cyclone DDS,
# Google Benchmark for pecman-bench-onboard, can-utils for the HIL
# scenarios' candump/canplayer on a native vcan host. The arm64 yaml-cpp
# and Cyclone DDS for the cross build are in cross.sh
# (PECMAN_CROSS_PACKAGES / PECMAN_CROSS_EXTRACT).
PECMAN_PACKAGES+=(libyaml-cpp-dev cyclonedds-dev cyclonedds-tools libbenchmark-dev can-utils)
