// Links no OpenCV: cross_checks.sh no-opencv-selftest must accept it.
#include <cstdio>

int main() { return std::puts("plain") >= 0 ? 0 : 1; }
