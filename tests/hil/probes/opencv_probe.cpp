// Links OpenCV on purpose: cross_checks.sh no-opencv-selftest must reject it.
#include <opencv2/core.hpp>

int main() { return cv::getNumberOfCPUs() > 0 ? 0 : 1; }
