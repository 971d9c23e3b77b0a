# Map ingest (central/mapping): OpenCV (+ contrib for ximgproc thinning),
# libyaml for map_server YAML, Google Benchmark for pecman-bench-mapping.
PECMAN_PACKAGES+=(libopencv-dev libopencv-contrib-dev libyaml-dev libbenchmark-dev)
