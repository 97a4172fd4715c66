# tests/apps: suites of this stage (icetank_add_test_suite, see tests/CMakeLists.txt).
