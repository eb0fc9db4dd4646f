# The hardening Debian builds its own packages with (dpkg-buildflags): glibc's checked
# variants of memcpy, sprintf, read and the like (_FORTIFY_SOURCE=2, which needs an optimised
# build, so not in Debug), stack protection of functions with local arrays, and relocations
# read-only and bound at start. Debian's compiler already makes position-independent
# executables. For every target of the project, tests included, so that they test what ships.
option(EGOREACH_HARDENING "Build with Debian's hardening flags" ON)
if(EGOREACH_HARDENING)
  add_compile_definitions($<$<NOT:$<CONFIG:Debug>>:_FORTIFY_SOURCE=2>)
  add_compile_options(-fstack-protector-strong)
  add_link_options(LINKER:-z,relro LINKER:-z,now)
endif()
