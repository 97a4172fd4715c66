# Instrumented builds (tools/sanitize.sh, tools/fuzz.sh). Included before any target is defined, so that
# every icetank library, test and fuzz target is compiled the same way.
#   ICETANK_SANITIZE  AddressSanitizer + UndefinedBehaviorSanitizer; undefined behaviour aborts (no recovery),
#                     so a report fails the test that triggered it.
#   ICETANK_FUZZ      the libFuzzer targets of tests/fuzz (clang only); implies ICETANK_SANITIZE and adds
#                     libFuzzer's coverage instrumentation (-fsanitize=fuzzer-no-link) to the libraries.
option(ICETANK_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(ICETANK_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only; implies ICETANK_SANITIZE)" OFF)
if(ICETANK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ICETANK_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ "
                        "-DCMAKE_C_COMPILER=clang (Debian: apt-get install clang libclang-rt-14-dev)")
  endif()
  set(ICETANK_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(ICETANK_SANITIZE)
  set(_icetank_san -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_compile_options(${_icetank_san})
  add_link_options(${_icetank_san})
endif()
