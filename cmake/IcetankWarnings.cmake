# One INTERFACE target carrying the warning flags; every icetank target links it PRIVATE.
# -Wshadow=local is GCC's (clang, used by the fuzz build, has no such option).
add_library(icetank_warnings INTERFACE)
target_compile_options(icetank_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic>
  $<$<COMPILE_LANG_AND_ID:CXX,GNU>:-Wshadow=local>
  $<$<COMPILE_LANGUAGE:CXX>:-Wnon-virtual-dtor -Wno-unused-parameter>)
if(ICETANK_WERROR)
  target_compile_options(icetank_warnings INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-Werror>)
endif()
