#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer: builds the Catch2 suites with clang into ./build-asan
# (RelWithDebInfo at -O1, every icetank target instrumented, undefined behaviour fatal) and runs them through
# CTest. The same build holds the libFuzzer targets (ICETANK_FUZZ=ON), so tools/fuzz.sh can reuse it:
#   ICETANK_FUZZ_BUILD_DIR=build-asan tools/fuzz.sh 30
# Arguments go to ctest (default: every Catch2 suite at 1 thread, the set CI runs; see docs/fuzzing.md).
# Zero reports are required: any report aborts its test, which fails.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/install-deps.sh"
build="${ICETANK_ASAN_BUILD_DIR:-$root/build-asan}"
jobs="${ICETANK_BUILD_JOBS:-$(nproc)}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DICETANK_FUZZ=ON -DICETANK_BUILD_PERF=OFF >/dev/null
# The suites only (the shell-driven tests need the full command line and Chromium; the normal build runs them).
mapfile -t suites < <(grep -ho 'icetank_add_test_suite([a-z_0-9]*' "$root"/tests/*/CMakeLists.txt | sed 's/.*(//')
cmake --build "$build" -j "$jobs" $(printf -- '--target %s ' "${suites[@]}") \
  --target fuzz_scenario_xml fuzz_obj_mesh fuzz_floe_file fuzz_sweep fuzz_result_reader
# detect_leaks: LeakSanitizer too. suppressions: narrow, documented library findings (docs/fuzzing.md).
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1:suppressions=$root/tools/asan.supp"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$root/tools/ubsan.supp"
export LSAN_OPTIONS="suppressions=$root/tools/lsan.supp"
cd "$build"
ctest --output-on-failure -j "${ICETANK_TEST_JOBS:-2}" -R '\.t1$' "$@"
