# pecman::warnings: the project's warning set, linked by every target it owns.
add_library(pecman_warnings INTERFACE)
add_library(pecman::warnings ALIAS pecman_warnings)
target_compile_options(pecman_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
  -Wnull-dereference -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
if(PECMAN_WERROR)
  target_compile_options(pecman_warnings INTERFACE -Werror)
endif()

if(PECMAN_SANITIZE)
  string(REPLACE ";" "," _san "${PECMAN_SANITIZE}")
  add_compile_options(-fsanitize=${_san} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${_san})
endif()
