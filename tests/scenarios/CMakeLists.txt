# tests/scenarios: suites of this stage (icetank_add_test_suite, see tests/CMakeLists.txt).
icetank_add_test_suite(test_vessel_control SOURCES test_vessel_control.cpp LIBS icetank_scenarios)
# Ice field generation (scenarios/icefield): one suite per concept.
icetank_add_test_suite(test_icefield_random SOURCES test_icefield_random.cpp LIBS icetank_scenarios)
