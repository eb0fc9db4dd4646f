# egoreach_target_warnings(<target>): the project's warning set, as errors when
# EGOREACH_WARNINGS_AS_ERRORS is on (CI turns it on).
function(egoreach_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
    -Wno-sign-conversion)
  if(EGOREACH_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
