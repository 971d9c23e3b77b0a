# Full-system demo (tools/demo, pecman-demo; tests/integration/demo):
# OpenCV for demo.png / demo.mp4 (videoio's FFmpeg backend), nlohmann-json
# for metrics.json, Cyclone DDS for the recorder; procps (ps) for
# tools/soak.sh. python3 + matplotlib are not used by the demo.
PECMAN_PACKAGES+=(libopencv-dev nlohmann-json3-dev cyclonedds-dev cyclonedds-tools procps)
