# pecman-onboard (onboard/app): libyaml for the config loader, Cyclone DDS,
# Google Benchmark for pecman-bench-onboard, can-utils for the HIL
# scenarios' candump/canplayer on a native vcan host. The arm64 libyaml
# and Cyclone DDS for the cross build are in cross.sh
# (PECMAN_CROSS_PACKAGES / PECMAN_CROSS_EXTRACT).
PECMAN_PACKAGES+=(libyaml-dev cyclonedds-dev cyclonedds-tools libbenchmark-dev can-utils)
