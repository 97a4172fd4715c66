#!/usr/bin/env bash
# Shows that the regression gate can fail (issue 7): the counts of one gate run (the perf.gate test's
# file, or a fresh callgrind run when it is missing) are compared with a doctored baseline in which one
# stage's figure is halved -- the measured stage is then 2x its baseline. Expects exit code 1 and a FAIL
# line that names that stage with both figures; then expects the same counts to pass a baseline equal to
# themselves (the comparison is not a constant failure) and a 5 % rise to pass the 10 % limit.
#   gate_can_fail.sh SOURCE_DIR BUILD_DIR
set -uo pipefail
src="$1" build="$2"
gate="$src/perf/gate/run_gate.sh"
work="$(mktemp -d "${TMPDIR:-/tmp}/icetank_gate_test.XXXXXX")"
trap 'rm -rf "$work"' EXIT
counts="$build/perf/gate_counts.txt"
if [[ ! -s "$counts" ]]; then
  "$gate" "$build" --counts-out "$work/counts.txt" --baseline "$src/perf/gate/baseline.txt" >/dev/null || true
  counts="$work/counts.txt"
fi
[[ -s "$counts" ]] || { echo "no gate counts could be measured"; exit 1; }
status=0

stage=narrow_phase
grep -q "^$stage " "$counts" || stage=$(head -1 "$counts" | cut -d' ' -f1)
awk -v s="$stage" '$1 == s { printf "%s %d\n", $1, $2 / 2; next } { print }' "$counts" > "$work/doctored.txt"
out=$("$gate" --counts-in "$counts" --baseline "$work/doctored.txt" 2>&1); rc=$?
echo "$out"
if [[ $rc -ne 1 ]]; then echo "EXPECTED exit code 1 with a halved $stage baseline, got $rc"; status=1; fi
measured=$(awk -v s="$stage" '$1 == s { print $2 }' "$counts")
halved=$(awk -v s="$stage" '$1 == s { print $2 }' "$work/doctored.txt")
if ! grep -q "^FAIL stage=$stage instructions=$measured baseline=$halved " <<< "$out"; then
  echo "EXPECTED a FAIL line naming stage $stage with $measured and $halved"; status=1
fi
if [[ $(grep -c '^FAIL' <<< "$out") -ne 1 ]]; then echo "EXPECTED exactly one failing stage"; status=1; fi

# The same counts against themselves, and against a baseline 5 % lower (+5.3 %, under the limit): pass.
out=$("$gate" --counts-in "$counts" --baseline "$counts" 2>&1) || { echo "$out"; echo "EXPECTED pass against itself"; status=1; }
awk '{ printf "%s %d\n", $1, $2 / 1.05 }' "$counts" > "$work/five.txt"
out=$("$gate" --counts-in "$counts" --baseline "$work/five.txt" 2>&1) || { echo "$out"; echo "EXPECTED pass at +5 %"; status=1; }
# ... and 15 % more on every stage fails every stage.
awk '{ printf "%s %d\n", $1, $2 / 1.15 }' "$counts" > "$work/fifteen.txt"
out=$("$gate" --counts-in "$counts" --baseline "$work/fifteen.txt" 2>&1)
if [[ $? -ne 1 || $(grep -c '^FAIL' <<< "$out") -ne $(wc -l < "$counts") ]]; then
  echo "$out"; echo "EXPECTED every stage to fail at +15 %"; status=1
fi
[[ $status -eq 0 ]] && echo "gate_can_fail: the gate fails on a regression and names the stage"
exit $status
