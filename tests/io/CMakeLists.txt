# tests/io: suites of this stage (icetank_add_test_suite, see tests/CMakeLists.txt).
icetank_add_test_suite(test_floe_file SOURCES test_floe_file.cpp LIBS icetank_io)
icetank_add_test_suite(test_obj_mesh SOURCES test_obj_mesh.cpp LIBS icetank_io)
icetank_add_test_suite(test_csv SOURCES test_csv_writer.cpp LIBS icetank_io)
icetank_add_test_suite(test_hdf5 SOURCES test_hdf5_result.cpp test_hostile_result_files.cpp LIBS icetank_io)
# Froude scaling of result files (issue 17): hand-worked 1:40 example, round trip.
icetank_add_test_suite(test_froude_scaling SOURCES test_froude_scaling.cpp LIBS icetank_io)
icetank_add_test_suite(test_render SOURCES test_render_png.cpp LIBS icetank_io ZLIB::ZLIB)
icetank_add_test_suite(test_scenario_reader SOURCES test_scenario_reader.cpp LIBS icetank_io)
icetank_add_test_suite(test_scenario_limits SOURCES test_scenario_limits.cpp LIBS icetank_io)
# Hostile input (issue 15): the one strict number parser in every reader, bounded file reads.
icetank_add_test_suite(test_strict_numbers SOURCES test_strict_numbers.cpp LIBS icetank_io)
icetank_add_test_suite(test_input_file SOURCES test_input_file.cpp LIBS icetank_io)
