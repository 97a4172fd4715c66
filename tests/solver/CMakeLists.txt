# tests/solver: suites of this stage (icetank_add_test_suite, see tests/CMakeLists.txt).
icetank_add_test_suite(test_friction SOURCES test_friction.cpp LIBS icetank_solver)
icetank_add_test_suite(test_crushing_constraint SOURCES test_crushing_constraint.cpp LIBS icetank_library)
icetank_add_test_suite(test_momentum_conservation SOURCES test_momentum_conservation.cpp LIBS icetank_solver)
icetank_add_test_suite(test_impulse_limit SOURCES test_impulse_limit.cpp LIBS icetank_solver)
