#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz) with clang, ASan and UBSan into ./build-fuzz and runs each for
# SECONDS (default 60) on a copy of its seed corpus, one after the other, in-process (one core). Prints per target
# the executions libFuzzer reports; exits non-zero at the first crash, leak, timeout or out-of-memory, with the
# reproducer left in build-fuzz/findings/<target>/ (fuzz_result_reader: at the first one outside libhdf5).
# Usage: tools/fuzz.sh [SECONDS] [TARGET...]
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
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 ${ICETANK_ASAN_DEBUG_INFO:--gline-tables-only}" \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DICETANK_FUZZ=ON -DICETANK_BUILD_TESTS=OFF \
    -DICETANK_BUILD_PERF=OFF >/dev/null
fi
cmake --build "$build" -j "$jobs" $(printf -- '--target %s ' "${targets[@]}")
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:suppressions=$root/tools/asan.supp"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$root/tools/ubsan.supp"
export LSAN_OPTIONS="suppressions=$root/tools/lsan.supp"
# Replays reproducer $2 of target $1 alone (timeout $3 s), with complete allocation stacks so that the
# suppressions in tools/lsan.supp can match HDF5's own frames, and prints what it is:
#   clean    it ran without a report (a leak suppressed as HDF5's own, or a crash that needs the state the
#            fuzzer had built up: one that libhdf5 left behind after silencing an earlier overflow)
#   libhdf5  a crash, hang or allocation whose first frame outside the sanitizer and libFuzzer runtimes, the
#            allocator and libc's memory functions lies in libhdf5 (the C library): HDF5's own
#   ours     anything else, and every leak that survives the suppressions
# An out-of-memory reproducer is replayed with a 1 GiB malloc limit under a 4 GiB RSS limit: a report of the
# RSS limit names no allocation, one of the malloc limit names the allocation's stack. The result reader's
# own buffers stay below 8 x 1032 x 64 KiB = 528 MiB (8-byte values of 1-byte elements, deflated 1032-fold,
# at -max_len).
classify() {
  local target=$1 input=$2 limit=$3 out memory=(-rss_limit_mb=2048) unwind=":fast_unwind_on_malloc=0"
  case "$input" in */oom-*) memory=(-rss_limit_mb=4096 -malloc_limit_mb=1024) ;; esac
  # A timeout's stack is taken in libFuzzer's alarm handler, where only the fast unwinder works (the slow one
  # prints "<empty stack>", which would name no library); the slow one is for leaks' allocation stacks.
  case "$input" in */timeout-*) unwind="" ;; esac
  if out=$(ASAN_OPTIONS="$ASAN_OPTIONS$unwind" "$build/tests/fuzz/$target" -timeout="$limit" \
           "${memory[@]}" "$input" 2>&1); then
    echo clean
  elif grep -q 'LeakSanitizer: detected memory leaks' <<<"$out"; then
    echo ours
  elif awk -v runtime='__sanitizer|__asan|__lsan|__interceptor_|fuzzer::|libc\\.so|sysdeps' \
            -v alloc=' in (malloc|calloc|realloc|free|operator new)' \
            '/^ +#[0-9]+ / { if ($0 ~ runtime || $0 ~ alloc) next; print; exit }' <<<"$out" |
       grep -q 'libhdf5_serial\.so'; then
    echo libhdf5
  else
    echo ours
  fi
}
for t in "${targets[@]}"; do
  work="$build/fuzz-corpus/$t"
  findings="$build/findings/$t"
  mkdir -p "$work" "$findings"
  cp -n "$root/tests/fuzz/corpus/$t/"* "$work/" 2>/dev/null || true
  log="$build/findings/$t.log"
  # Inputs larger than a reader's interesting structures only slow the search (a mesh of 4 KiB has ~100 faces).
  case "$t" in
    fuzz_obj_mesh) max_len=4096 ;;
    fuzz_result_reader) max_len=65536 ;;   # the seed result files are 41 and 50 KiB
    *) max_len=16384 ;;
  esac
  # libhdf5 1.10.8 itself crashes, hangs and allocates gigabytes on some corrupted files, all while
  # reading a variable-length string (docs/fuzzing.md): the result reader runs in fork mode past crashes,
  # leaks, timeouts and out-of-memory, and each reproducer is replayed and classified below. Its timeout is
  # 3 s, not 10: HDF5's hangs are endless loops, and each one costs the campaign the whole timeout.
  extra=()
  limit=10
  if [ "$t" = fuzz_result_reader ]; then
    extra=(-fork=1 -ignore_crashes=1)
    limit=3
  fi
  # -rss_limit_mb: a reader must refuse, not allocate, a huge input; -timeout: no input may take 10 s.
  status=0
  "$build/tests/fuzz/$t" "$work" -max_total_time="$seconds" -timeout="$limit" "${extra[@]}" \
    -rss_limit_mb=2048 -max_len="$max_len" -print_final_stats=1 -artifact_prefix="$findings/" >"$log" 2>&1 ||
    status=$?
  # In fork mode libFuzzer exits non-zero after any ignored crash; there the reproducers decide (below), as
  # long as the campaign ran to its end.
  if [ "$status" -ne 0 ] && { [ ${#extra[@]} -eq 0 ] || ! grep -q '^INFO: fuzzed for' "$log"; }; then
    tail -50 "$log"
    echo "fuzz: $t FAILED (reproducer in $findings/, log $log)"
    exit 1
  fi
  declare -A kinds=([clean]=0 [libhdf5]=0)
  for artifact in "$findings"/crash-* "$findings"/leak-* "$findings"/oom-* "$findings"/timeout-*; do
    [ -e "$artifact" ] || continue
    kind=$(classify "$t" "$artifact" "$limit")
    if [ "$kind" = ours ]; then
      ASAN_OPTIONS="$ASAN_OPTIONS:fast_unwind_on_malloc=0" "$build/tests/fuzz/$t" -timeout="$limit" \
        -rss_limit_mb=2048 "$artifact" 2>&1 | tail -40 || true
      echo "fuzz: $t FAILED: $artifact is a finding outside libhdf5"
      exit 1
    fi
    kinds[$kind]=$((kinds[$kind] + 1))
    mkdir -p "$findings/$kind" && mv "$artifact" "$findings/$kind/"
  done
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || true)
  [ -n "$execs" ] || execs=$(grep -o '^#[0-9]*' "$log" | tail -1 | tr -d '#')   # fork mode prints #N lines
  note=""
  [ $((kinds[libhdf5] + kinds[clean])) -eq 0 ] ||
    note=", reproducers: ${kinds[libhdf5]} inside libhdf5, ${kinds[clean]} clean when replayed (docs/fuzzing.md)"
  echo "fuzz: $t ok, ${execs:-?} executions in ${seconds} s$note"
  unset kinds
done
