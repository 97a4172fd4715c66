#!/usr/bin/env bash
# The jammed benchmark's preparation of large jams (perf/RESULTS.md 12.2): a jam driven with a fixed PGS
# count (--jam-iterations) and settled at the scene's solver (--settle-steps) must time its steps at the
# scene's own solver (error control at 0.003, not the jam's fixed count), from one checkpoint, with the same
# state hash at 1 and 2 threads; and a timed run with another solver (--solver nncg) from that checkpoint
# must run that solver, again with one hash at both thread counts.
set -euo pipefail
exe="${1:?usage: jammed_prepare.sh BUILD_DIR}/perf/jammed_bench"
work="$(mktemp -d "${TMPDIR:-/tmp}/icetank_jammed_prepare.XXXXXX")"
trap 'rm -rf "$work"' EXIT
out=$("$exe" --floes 300 --box-hull --steps 2 --jam-steps 60 --jam-iterations 10 --settle-steps 3 \
        --checkpoint-out "$work/jam.ck")
echo "$out" | grep -v '^jammed_stage'
grep -q '^# settled: 3 steps' <<<"$out" || { echo "jammed_prepare: no settle phase"; exit 1; }
grep -q '^# timed steps: solver pgs, tolerance 0.003, cap 2000 iterations' <<<"$out" ||
  { echo "jammed_prepare: the timed steps did not run the scene's solver"; exit 1; }
grep -q 'same_hash=yes' <<<"$out" || { echo "jammed_prepare: 1 and 2 threads differ"; exit 1; }
nncg=$("$exe" --floes 300 --box-hull --steps 2 --from-checkpoint "$work/jam.ck" --solver nncg --tolerance 0.0003)
grep -q '^# timed steps: solver nncg, tolerance 0.0003' <<<"$nncg" || { echo "jammed_prepare: no nncg run"; exit 1; }
grep -q 'same_hash=yes' <<<"$nncg" || { echo "jammed_prepare: nncg at 1 and 2 threads differs"; exit 1; }
h_pgs=$(grep -o 'threads=1 .*hash=0x[0-9a-f]*' <<<"$out" | grep -o 'hash=0x[0-9a-f]*')
h_nncg=$(grep -o 'threads=1 .*hash=0x[0-9a-f]*' <<<"$nncg" | grep -o 'hash=0x[0-9a-f]*')
[[ -n "$h_pgs" && "$h_pgs" != "$h_nncg" ]] || { echo "jammed_prepare: nncg gave PGS's state"; exit 1; }
echo "jammed_prepare: ok (pgs $h_pgs, nncg $h_nncg)"
