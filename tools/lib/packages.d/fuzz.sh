# Fuzzing (tests/fuzz, `pecman fuzz`, docs/RELIABILITY.md): clang-14 with
# libFuzzer and the sanitizer runtimes (Debian ships them in libclang-rt-14-dev).
PECMAN_PACKAGES+=(clang-14 libclang-rt-14-dev)
