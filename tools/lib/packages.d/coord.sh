# Corridor coordination (central/coord, tools/sim/corridor): OpenCV for the
# Fig. 5-style snapshot figure and the MP4 animation (videoio with its FFmpeg
# backend), nlohmann-json for DIR/summary.json. central/coord itself needs
# nothing beyond the core (Eigen).
PECMAN_PACKAGES+=(libopencv-dev nlohmann-json3-dev)
