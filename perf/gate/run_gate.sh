#!/usr/bin/env bash
# Performance regression gate (issue 7). Runs perf/gate/gate_workloads (one tiny fixed workload per stage,
# 1 thread) once under callgrind, which counts instructions of the measured regions only; compares each
# stage's count with the committed baseline and fails when a stage costs more than LIMIT % more.
#
#   perf/gate/run_gate.sh BUILD_DIR [--update] [--baseline FILE] [--counts-out FILE] [--counts-in FILE]
#                                   [--limit PERCENT]
#
#   --update         rewrite the baseline with the measured counts (an intended change commits both)
#   --baseline FILE  compare against FILE instead of perf/gate/baseline.txt
#   --counts-out F   also write the measured counts to F ("stage instructions" lines)
#   --counts-in F    skip the measurement and compare the counts in F (reuse of one callgrind run)
#   --limit P        allowed increase in percent (default 10)
#
# Exit codes: 0 pass, 1 a stage is over the limit (or missing), 2 usage or set-up error.
# Instruction counts depend on the binary: the committed baseline is for Debian 12, gcc 12, Release build.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
baseline="$here/baseline.txt"
update=0 counts_out="" counts_in="" limit=10 build=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --update) update=1 ;;
    --baseline) baseline="$2"; shift ;;
    --counts-out) counts_out="$2"; shift ;;
    --counts-in) counts_in="$2"; shift ;;
    --limit) limit="$2"; shift ;;
    -*) echo "run_gate: unknown option $1" >&2; exit 2 ;;
    *) build="$1" ;;
  esac
  shift
done

[[ -n "$counts_out" ]] && rm -f "$counts_out"   # never leave a stale file behind a failed run
work="$(mktemp -d "${TMPDIR:-/tmp}/icetank_gate.XXXXXX")"
trap 'rm -rf "$work"' EXIT
counts="$work/counts.txt"

if [[ -n "$counts_in" ]]; then
  [[ -r "$counts_in" ]] || { echo "run_gate: cannot read counts file $counts_in" >&2; exit 2; }
  cp "$counts_in" "$counts"
else
  [[ -n "$build" ]] || { echo "usage: run_gate.sh BUILD_DIR [--update] [--baseline FILE] [--counts-out FILE]" >&2; exit 2; }
  exe="$build/perf/gate_workloads"
  [[ -x "$exe" ]] || { echo "run_gate: $exe not found (build the gate_workloads target)" >&2; exit 2; }
  command -v valgrind >/dev/null || { echo "run_gate: valgrind not installed (apt-get install valgrind)" >&2; exit 2; }
  # --instr-atstart=no: set-up code runs uninstrumented; each stage's CALLGRIND_DUMP_STATS_AT writes one
  # file cg.out.N whose "desc: Trigger: Client Request: STAGE" names it and "totals:" holds the Ir count.
  start=$(date +%s)
  ICETANK_THREADS=1 valgrind --tool=callgrind --instr-atstart=no --callgrind-out-file="$work/cg.out" \
    "$exe" > "$work/stdout.txt" 2> "$work/valgrind.txt" || {
      echo "run_gate: gate_workloads failed under valgrind:" >&2; tail -40 "$work/valgrind.txt" | cut -c1-200 >&2; cat "$work/stdout.txt" >&2; exit 2; }
  : > "$counts"
  for f in "$work"/cg.out.*; do
    [[ -e "$f" ]] || continue
    stage=$(sed -n 's/^desc: Trigger: Client Request: //p' "$f" | head -1)
    ir=$(sed -n 's/^totals: *\([0-9]*\).*/\1/p' "$f" | head -1)
    [[ -n "$ir" ]] || ir=$(sed -n 's/^summary: *\([0-9]*\).*/\1/p' "$f" | head -1)
    [[ -n "$stage" && -n "$ir" ]] && echo "$stage $ir" >> "$counts"
  done
  [[ -s "$counts" ]] || { echo "run_gate: no callgrind dumps found" >&2; exit 2; }
  echo "run_gate: measured $(wc -l < "$counts") stages in $(( $(date +%s) - start )) s (callgrind, 1 thread)"
fi
[[ -n "$counts_out" ]] && cp "$counts" "$counts_out"

if [[ $update -eq 1 ]]; then
  {
    echo "# stage instructions -- perf/gate/run_gate.sh baseline (callgrind Ir of the measured region, 1 thread)."
    echo "# Toolchain: Debian 12, gcc 12, CMAKE_BUILD_TYPE=Release. Update with: perf/gate/run_gate.sh BUILD --update"
    cat "$counts"
  } > "$baseline"
  echo "run_gate: baseline $baseline updated"
  exit 0
fi

[[ -r "$baseline" ]] || { echo "run_gate: cannot read baseline $baseline" >&2; exit 2; }
# One line per stage; FAIL lines name the stage and both figures.
awk -v limit="$limit" '
  NR == FNR { if ($0 !~ /^#/ && NF == 2) measured[$1] = $2; next }
  $0 ~ /^#/ || NF != 2 { next }
  {
    stage = $1; base = $2; seen[stage] = 1
    if (!(stage in measured)) { printf "FAIL stage=%s measured=missing baseline=%s\n", stage, base; bad = 1; next }
    change = 100.0 * (measured[stage] - base) / base
    verdict = change > limit ? "FAIL" : "ok"
    if (verdict == "FAIL") bad = 1
    printf "%-4s stage=%s instructions=%s baseline=%s change=%+.2f%% limit=+%s%%\n", verdict, stage, measured[stage], base, change, limit
  }
  END {
    for (s in measured) if (!(s in seen)) printf "note stage=%s instructions=%s not in the baseline (run --update)\n", s, measured[s]
    if (bad) { print "run_gate: FAILED: a stage is more than " limit " % more expensive than its baseline"; exit 1 }
    print "run_gate: passed"
  }' "$counts" "$baseline"
