# Catch2 suites, one executable per stage, each registered with CTest at 1 and 2 threads.
add_library(icetank_test_main OBJECT catch_main.cpp)
target_link_libraries(icetank_test_main PUBLIC Catch2::Catch2 icetank_kernels)

# icetank_add_test_suite(NAME SOURCES... LIBS lib...)
function(icetank_add_test_suite name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} $<TARGET_OBJECTS:icetank_test_main>)
  target_link_libraries(${name} PRIVATE Catch2::Catch2 icetank_warnings ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE ICETANK_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                             ICETANK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  foreach(threads 1 2)
    add_test(NAME ${name}.t${threads} COMMAND ${name} --threads ${threads})
    set_tests_properties(${name}.t${threads} PROPERTIES ENVIRONMENT "ICETANK_THREADS=${threads}"
                                                        TIMEOUT 900)
  endforeach()
endfunction()

add_subdirectory(kernels)
add_subdirectory(collision)
add_subdirectory(solver)
add_subdirectory(fracture)
add_subdirectory(io)
add_subdirectory(scenarios)
add_subdirectory(apps)
add_subdirectory(perf)
add_subdirectory(python)
