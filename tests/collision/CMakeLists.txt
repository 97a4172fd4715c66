# tests/collision: suites of this stage (icetank_add_test_suite, see tests/CMakeLists.txt).
icetank_add_test_suite(test_sat SOURCES test_sat.cpp LIBS icetank_collision CGAL::CGAL)
icetank_add_test_suite(test_hull_slicer SOURCES test_hull_slicer.cpp LIBS icetank_library)
