# Fleet server (central/fleet, pecman-central): libyaml for the config,
# Google Benchmark + moodycamel::ConcurrentQueue (header-only, the peer
# measured beside the delta log) for pecman-bench-fleet. Cyclone DDS, OpenCV
# and Eigen come from the dds/mapping/core areas.
PECMAN_PACKAGES+=(libyaml-dev libbenchmark-dev libconcurrentqueue-dev)
