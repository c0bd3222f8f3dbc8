# bouncekit_warnings: the warning set every target builds with, warning-free.
add_library(bouncekit_warnings INTERFACE)
target_compile_options(bouncekit_warnings INTERFACE -Wall -Wextra -Wpedantic)
option(BOUNCEKIT_WERROR "Treat warnings as errors" OFF)
if(BOUNCEKIT_WERROR)
  target_compile_options(bouncekit_warnings INTERFACE -Werror)
endif()
