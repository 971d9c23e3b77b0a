# DDS / message layer (shared/msg): Cyclone DDS C API and idlc.
PECMAN_PACKAGES+=(cyclonedds-dev cyclonedds-tools)
