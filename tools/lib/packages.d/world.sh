# World simulator (tools/world, pecman-world): libyaml for config/world.yaml,
# nlohmann-json for world-summary.json, Cyclone DDS (shared/msg), Google
# Benchmark for pecman-bench-world (optional).
PECMAN_PACKAGES+=(libyaml-dev nlohmann-json3-dev cyclonedds-dev cyclonedds-tools libbenchmark-dev)
