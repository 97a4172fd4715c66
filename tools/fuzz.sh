#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz) with clang, ASan and UBSan into ./build-fuzz and runs each for
# SECONDS (default 60) on a copy of its seed corpus, one after the other, in-process (one core). Prints per target
# the executions libFuzzer reports; exits non-zero at the first crash, leak, timeout or out-of-memory, with the
# reproducer left in build-fuzz/findings/<target>/. Usage: tools/fuzz.sh [SECONDS] [TARGET...]
#   ICETANK_FUZZ_BUILD_DIR=build-asan reuses the build of tools/sanitize.sh (CI does this).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_scenario_xml fuzz_obj_mesh fuzz_floe_file fuzz_sweep fuzz_result_reader)
build="${ICETANK_FUZZ_BUILD_DIR:-$root/build-fuzz}"
case "$build" in /*) ;; *) build="$root/$build" ;; esac
jobs="${ICETANK_BUILD_JOBS:-$(nproc)}"
"$root/tools/install-deps.sh"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DICETANK_FUZZ=ON -DICETANK_BUILD_TESTS=OFF \
    -DICETANK_BUILD_PERF=OFF >/dev/null
fi
cmake --build "$build" -j "$jobs" $(printf -- '--target %s ' "${targets[@]}")
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$root/tools/ubsan.supp"
export LSAN_OPTIONS="suppressions=$root/tools/lsan.supp"
for t in "${targets[@]}"; do
  work="$build/fuzz-corpus/$t"
  findings="$build/findings/$t"
  mkdir -p "$work" "$findings"
  cp -n "$root/tests/fuzz/corpus/$t/"* "$work/" 2>/dev/null || true
  log="$build/findings/$t.log"
  # -rss_limit_mb: a reader must refuse, not allocate, a huge input; -timeout: no input may take 10 s.
  if ! "$build/tests/fuzz/$t" "$work" -max_total_time="$seconds" -timeout=10 \
       -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 -artifact_prefix="$findings/" >"$log" 2>&1; then
    tail -50 "$log"
    echo "fuzz: $t FAILED (reproducer in $findings/, log $log)"
    exit 1
  fi
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || echo '?')
  echo "fuzz: $t ok, $execs executions in ${seconds} s"
done
