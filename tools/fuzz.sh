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
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:suppressions=$root/tools/asan.supp"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$root/tools/ubsan.supp"
export LSAN_OPTIONS="suppressions=$root/tools/lsan.supp"
for t in "${targets[@]}"; do
  work="$build/fuzz-corpus/$t"
  findings="$build/findings/$t"
  mkdir -p "$work" "$findings"
  cp -n "$root/tests/fuzz/corpus/$t/"* "$work/" 2>/dev/null || true
  log="$build/findings/$t.log"
  # Inputs larger than a reader's interesting structures only slow the search (a mesh of 4 KiB has ~100 faces).
  case "$t" in
    fuzz_obj_mesh) max_len=4096 ;;
    fuzz_result_reader) max_len=65536 ;;   # the seed result file is 41 KiB
    *) max_len=16384 ;;
  esac
  # libhdf5 1.10.8 itself crashes on some corrupted files (docs/fuzzing.md): the result reader runs in fork
  # mode past crashes, and each crash is replayed below; only one with libhdf5 in its top four frames (under
  # memcpy and its interceptor) is excused.
  extra=()
  [ "$t" = fuzz_result_reader ] && extra=(-fork=1 -ignore_crashes=1)
  # -rss_limit_mb: a reader must refuse, not allocate, a huge input; -timeout: no input may take 10 s.
  if ! "$build/tests/fuzz/$t" "$work" -max_total_time="$seconds" -timeout=10 "${extra[@]}" \
       -rss_limit_mb=2048 -max_len="$max_len" -print_final_stats=1 -artifact_prefix="$findings/" >"$log" 2>&1; then
    tail -50 "$log"
    echo "fuzz: $t FAILED (reproducer in $findings/, log $log)"
    exit 1
  fi
  library_crashes=0
  for crash in "$findings"/crash-*; do
    [ -e "$crash" ] || continue
    replay=$("$build/tests/fuzz/$t" "$crash" 2>&1 || true)
    if grep -qE '^ +#[0-3] .*libhdf5' <<<"$replay"; then
      library_crashes=$((library_crashes + 1))
      mkdir -p "$findings/libhdf5" && mv "$crash" "$findings/libhdf5/"
    else
      tail -40 <<<"$replay"
      echo "fuzz: $t FAILED: $crash crashes outside libhdf5"
      exit 1
    fi
  done
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || true)
  [ -n "$execs" ] || execs=$(grep -o '^#[0-9]*' "$log" | tail -1 | tr -d '#')   # fork mode prints #N lines
  note=""
  [ "$library_crashes" -eq 0 ] || note=", $library_crashes crashes inside libhdf5 (docs/fuzzing.md)"
  echo "fuzz: $t ok, ${execs:-?} executions in ${seconds} s$note"
done
