# Helpers shared by the integration tests (child processes).
pecman_add_library(test_process SOURCES process.cpp)
