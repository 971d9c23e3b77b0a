# Cross build for the Raspberry Pi 5 (aarch64), packaging, flashing and the
# HIL VM (cross/, tests/hil/, `pecman cross|flash|hil`). See docs/CROSS.md.
# Host packages, installed by every `pecman setup` (so `pecman test` can run
# the cross and HIL tests):
PECMAN_PACKAGES+=(crossbuild-essential-arm64 dpkg-dev file qemu-system-arm cpio kmod
                  openssh-client python3)

# Target (arm64) libraries, installed by `pecman cross` only, after
# `dpkg --add-architecture arm64` (they cannot be in PECMAN_PACKAGES: apt
# does not know :arm64 names before that). Only Multi-Arch: same packages
# co-install with their amd64 twins; other areas add their onboard
# dependencies here.
PECMAN_CROSS_PACKAGES+=(cyclonedds-dev:arm64 libyaml-0-2:arm64 libyaml-dev:arm64)
# -dev packages that are NOT Multi-Arch: same (installing them would remove
# the host's): downloaded and unpacked into build/aarch64/_deps/root, which
# the aarch64 preset puts on CMAKE_PREFIX_PATH. Their runtime libraries
# belong in PECMAN_CROSS_PACKAGES too (dpkg-shlibdeps needs them installed).
# None at present: libyaml-dev is Multi-Arch: same (yaml-cpp's -dev was not).
PECMAN_CROSS_EXTRACT+=()
# Host tools the cross build itself needs (a subset of PECMAN_PACKAGES).
PECMAN_CROSS_HOST_PACKAGES+=(cmake ninja-build crossbuild-essential-arm64 dpkg-dev file
                             cyclonedds-tools libeigen3-dev)
