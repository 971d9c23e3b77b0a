# Onboard hardware drivers (the only code that touches file descriptors).
add_subdirectory(can)
