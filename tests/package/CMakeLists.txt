# The Debian package (label package): built with cpack from the finished build, linted,
# installed on this machine, run from its installed location and removed. It installs into
# /usr, so it runs alone and only as root (CI); elsewhere it skips with a message.
add_test(NAME test_debian_package
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_debian_package.sh
    ${PROJECT_BINARY_DIR} ${CMAKE_CPACK_COMMAND} ${PROJECT_VERSION})
set_tests_properties(test_debian_package PROPERTIES
  LABELS package RUN_SERIAL TRUE TIMEOUT 900 SKIP_RETURN_CODE 77)
