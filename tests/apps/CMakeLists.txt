# tests/apps: suites of this stage (icetank_add_test_suite, see tests/CMakeLists.txt).
# icetank sweep end to end (serial, --jobs 2, array tasks, mpirun -n 2/3, failing run, restart, bad input).
add_test(NAME test_sweep_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep.sh $<TARGET_FILE:icetank>
         ${PROJECT_SOURCE_DIR}/tests/data/sweep ${CMAKE_CURRENT_BINARY_DIR}/sweep_work)
set_tests_properties(test_sweep_cli PROPERTIES TIMEOUT 300)
