# CMake toolchain file: aarch64 Linux (Raspberry Pi 5 = 4x Cortex-A76), GNU
# cross compiler `aarch64-linux-gnu-*` (Debian: crossbuild-essential-arm64).
#
# Target libraries come from one of two places, nothing is hard-coded:
#   - Debian multiarch (default, PECMAN_SYSROOT empty): `apt-get install
#     foo-dev:arm64` puts them in /usr/lib/aarch64-linux-gnu beside the host
#     ones; the Debian cross gcc searches there already.
#   - a sysroot (PECMAN_SYSROOT=/path, e.g. a mounted Raspberry Pi OS root):
#     compiler --sysroot and every find_* are re-rooted there.
# Optional: PECMAN_AARCH64_CPU (default cortex-a76) -> -mcpu=...;
#           PECMAN_CROSS_PREFIX (default aarch64-linux-gnu-) for the tools.
# Programs (idlc, code generators) are always taken from the host.

set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)

# try_compile() re-reads this file in a fresh project: forward our knobs.
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES
     PECMAN_SYSROOT PECMAN_AARCH64_CPU PECMAN_CROSS_PREFIX)

if(NOT DEFINED PECMAN_CROSS_PREFIX)
  set(PECMAN_CROSS_PREFIX aarch64-linux-gnu-)
endif()
if(NOT DEFINED PECMAN_AARCH64_CPU)
  set(PECMAN_AARCH64_CPU cortex-a76)
endif()
if(NOT DEFINED PECMAN_SYSROOT AND DEFINED ENV{PECMAN_SYSROOT})
  set(PECMAN_SYSROOT "$ENV{PECMAN_SYSROOT}")
endif()

set(CMAKE_C_COMPILER ${PECMAN_CROSS_PREFIX}gcc)
set(CMAKE_CXX_COMPILER ${PECMAN_CROSS_PREFIX}g++)
set(CMAKE_C_FLAGS_INIT "-mcpu=${PECMAN_AARCH64_CPU}")
set(CMAKE_CXX_FLAGS_INIT "-mcpu=${PECMAN_AARCH64_CPU}")

if(PECMAN_SYSROOT)
  set(CMAKE_SYSROOT "${PECMAN_SYSROOT}")
  list(APPEND CMAKE_FIND_ROOT_PATH "${PECMAN_SYSROOT}")
  set(ENV{PKG_CONFIG_SYSROOT_DIR} "${PECMAN_SYSROOT}")
endif()
# pkg-config: only the target's .pc files (multiarch dir, or the sysroot's).
set(ENV{PKG_CONFIG_LIBDIR}
    "${PECMAN_SYSROOT}/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/pkgconfig:${PECMAN_SYSROOT}/usr/share/pkgconfig")

# Host programs, target headers/libraries/packages. With no find root (the
# multiarch case) "ONLY" searches the normal prefixes, where the
# <prefix>/lib/aarch64-linux-gnu entries pick the arm64 libraries.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
