# World simulator (tools/world, pecman-world): yaml-cpp for config/world.yaml,
# nlohmann-json for world-summary.json, Cyclone DDS (shared/msg), Google
# Benchmark for pecman-bench-world (optional).
PECMAN_PACKAGES+=(libyaml-cpp-dev nlohmann-json3-dev cyclonedds-dev cyclonedds-tools libbenchmark-dev)
