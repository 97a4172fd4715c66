# One INTERFACE target carrying the warning flags; every icetank target links it PRIVATE.
add_library(icetank_warnings INTERFACE)
target_compile_options(icetank_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow=local -Wnon-virtual-dtor -Wno-unused-parameter>)
if(ICETANK_WERROR)
  target_compile_options(icetank_warnings INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-Werror>)
endif()
