# The pecman-onboard Debian package (CPack DEB), included from
# cross/CMakeLists.txt when PECMAN_PACKAGE is ON (the aarch64 preset).
# Contents (prefix /usr):
#   /usr/bin/pecman-onboard, /usr/bin/pecman-cantest   (those that are built)
#   /usr/lib/systemd/system/pecman-onboard.service     (not enabled by dpkg)
#   /usr/lib/pecman/pecman-can-setup                   (ExecStartPre)
#   /etc/pecman/onboard.yaml                           (conffile)
# `cmake --build build/aarch64 --target package` writes
# build/aarch64/pecman-onboard_<version>_<arch>.deb.

set(PECMAN_PACKAGE_PROGRAMS pecman-onboard pecman-cantest
    CACHE STRING "Executable targets installed by the package (when they exist)")
set(PECMAN_BIN_DIR /usr/bin)
set(PECMAN_LIBEXEC_DIR /usr/lib/pecman)
set(_packaged "")
foreach(_prog ${PECMAN_PACKAGE_PROGRAMS})
  if(TARGET ${_prog})
    install(TARGETS ${_prog} RUNTIME DESTINATION bin)
    list(APPEND _packaged ${_prog})
  endif()
endforeach()
message(STATUS "pecman-onboard package programs: ${_packaged}")

configure_file(${CMAKE_CURRENT_SOURCE_DIR}/debian/pecman-onboard.service.in
               ${CMAKE_CURRENT_BINARY_DIR}/pecman-onboard.service @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pecman-onboard.service DESTINATION lib/systemd/system)
install(PROGRAMS ${CMAKE_CURRENT_SOURCE_DIR}/debian/pecman-can-setup DESTINATION lib/pecman)
# The project's onboard config when it has one, else the minimal default.
if(EXISTS ${PROJECT_SOURCE_DIR}/config/onboard.yaml)
  set(_config ${PROJECT_SOURCE_DIR}/config/onboard.yaml)
else()
  set(_config ${CMAKE_CURRENT_SOURCE_DIR}/debian/onboard.yaml)
endif()
install(FILES ${_config} DESTINATION /etc/pecman RENAME onboard.yaml)

if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64)$")
  set(_deb_arch arm64)
else()
  execute_process(COMMAND dpkg --print-architecture OUTPUT_VARIABLE _deb_arch
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME pecman-onboard)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "PECMAN onboard client for the robot (Raspberry Pi 5)")
set(CPACK_PACKAGE_CONTACT "PECMAN maintainers <pecman@invalid>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_WARN_ON_ABSOLUTE_INSTALL_DESTINATION OFF)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE ${_deb_arch})
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# Library dependencies from the binaries (dpkg-shlibdeps reads aarch64 ELF
# and finds the arm64 multiarch libraries' packages); iproute2 for `ip`.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "iproute2")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    ${CMAKE_CURRENT_SOURCE_DIR}/debian/conffiles
    ${CMAKE_CURRENT_SOURCE_DIR}/debian/postinst
    ${CMAKE_CURRENT_SOURCE_DIR}/debian/prerm
    ${CMAKE_CURRENT_SOURCE_DIR}/debian/postrm)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_OUTPUT_FILE_PREFIX ${PROJECT_BINARY_DIR})
include(CPack)
