# Build-portability checks on the oldest Debian 12 point release (issue 13).
# pidfd_linkage: every translation unit that reaches pidfd_open compiles
# against the pre-deb12u15 <sys/pidfd.h> (no __BEGIN_DECLS) without a
# reference to a C++-mangled pidfd_* symbol.
add_test(NAME pidfd_linkage
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/pidfd_linkage_check.py
          --compile-commands ${PROJECT_BINARY_DIR}/compile_commands.json
          --root ${PROJECT_SOURCE_DIR}
          --work ${CMAKE_CURRENT_BINARY_DIR}/pidfd_linkage)
set_tests_properties(pidfd_linkage PROPERTIES LABELS unit TIMEOUT 300)

# `pecman setup` lists each missing package once.
add_test(NAME setup_packages COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/setup_packages_test.sh)
set_tests_properties(setup_packages PROPERTIES LABELS unit TIMEOUT 60)
