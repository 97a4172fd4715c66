# libFuzzer targets (ICETANK_FUZZ=ON, clang only): one per reader of user files. tools/fuzz.sh builds and
# runs them on the seed corpora in tests/fuzz/corpus/<target>; docs/fuzzing.md records the runs.
foreach(target fuzz_scenario_xml fuzz_obj_mesh fuzz_floe_file fuzz_sweep fuzz_result_reader)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE icetank_library icetank_sweep icetank_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
