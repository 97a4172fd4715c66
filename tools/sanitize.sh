#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer: builds the Catch2 suites with clang into ./build-asan
# (RelWithDebInfo at -O1, every icetank target instrumented, undefined behaviour fatal) and runs them through
# CTest. It is also CI's validation build (ICETANK_VALIDATE=ON, kernels/assert.hpp): ICETANK_ASSERT is on and
# the World is validated after every stage of every step the suites run, at no extra build. The same build
# holds the libFuzzer targets (ICETANK_FUZZ=ON), so tools/fuzz.sh can reuse it:
#   ICETANK_FUZZ_BUILD_DIR=build-asan tools/fuzz.sh 30
# Arguments go to ctest. Zero reports are required: any report aborts its test, which fails.
# Suites: ICETANK_ASAN_SUITES (blank-separated names, or "all"); the default is the set CI affords within its
# 30-minute budget on 2 cores: every reader and writer of files (io), the input validation and set-up of
# scenarios, the geometry kernels they call, the hull load split and Riska of issue 14, the World validation
# pass inside the step (docs/fuzzing.md lists it and why).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/install-deps.sh"
build="${ICETANK_ASAN_BUILD_DIR:-$root/build-asan}"
jobs="${ICETANK_BUILD_JOBS:-$(nproc)}"
# Line tables are all a sanitizer report needs (file:line in every frame) and cost a third of full debug
# information's object size and link time; ICETANK_ASAN_DEBUG_INFO=-g restores variables for a debugger.
debug_info="${ICETANK_ASAN_DEBUG_INFO:--gline-tables-only}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 $debug_info" \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DICETANK_FUZZ=ON -DICETANK_BUILD_PERF=OFF \
  -DICETANK_VALIDATE=ON >/dev/null
# The suites only (the shell-driven tests need the full command line and Chromium; the normal build runs them).
default_suites="test_floe_file test_obj_mesh test_csv test_hdf5 test_render test_scenario_reader
  test_strict_numbers test_input_file test_icefield_validation test_floe_list_validation test_check_matches_run
  test_sweep_plan test_hulls test_icefield_geometry test_mass_properties test_kernels
  test_hull_load_split test_riska_resistance test_froude_scaling test_world_validation_step test_piece_table
  test_power_cells test_broad_phase"
suites_spec="${ICETANK_ASAN_SUITES:-$default_suites}"
if [ "$suites_spec" = all ]; then
  mapfile -t suites < <(grep -ho 'icetank_add_test_suite([a-z_0-9]*' "$root"/tests/*/CMakeLists.txt | sed 's/.*(//')
else
  read -r -a suites <<<"$(echo $suites_spec)"
fi
cmake --build "$build" -j "$jobs" $(printf -- '--target %s ' "${suites[@]}") \
  --target fuzz_scenario_xml fuzz_obj_mesh fuzz_floe_file fuzz_sweep fuzz_result_reader
# detect_leaks: LeakSanitizer too. suppressions: narrow, documented library findings (docs/fuzzing.md).
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1:suppressions=$root/tools/asan.supp"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$root/tools/ubsan.supp"
export LSAN_OPTIONS="suppressions=$root/tools/lsan.supp"
cd "$build"
pattern="^($(IFS='|'; echo "${suites[*]}"))\.t1$"
ctest --output-on-failure -j "${ICETANK_TEST_JOBS:-2}" -R "$pattern" "$@"
