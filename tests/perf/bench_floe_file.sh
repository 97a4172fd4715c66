#!/usr/bin/env bash
# The 50 000-floe benchmark driver takes its floes from a floe file (issue 4): a field written with
# --write-floes and run back with --floe-file must give the same state hash as the generated field itself
# (the file holds 17 significant digits, so reading it back is bit-exact, and the walls and vessel are the same).
set -euo pipefail
exe="${1:?usage: bench_floe_file.sh BUILD_DIR}/perf/scene_step_bench"
work="$(mktemp -d "${TMPDIR:-/tmp}/icetank_bench_floes.XXXXXX")"
trap 'rm -rf "$work"' EXIT
generated=$("$exe" --floes 2000 --steps 3 --warmup 1 --only-threads 1 --write-floes "$work/floes.txt")
from_file=$("$exe" --floe-file "$work/floes.txt" --steps 3 --warmup 1 --only-threads 1)
lines=$(grep -c . "$work/floes.txt")
[[ "$lines" -ge 2000 ]] || { echo "bench_floe_file: expected >= 2000 floe lines, got $lines"; exit 1; }
h1=$(grep -o 'stage=scene_step.*hash=0x[0-9a-f]*' <<<"$generated" | grep -o 'hash=0x[0-9a-f]*')
h2=$(grep -o 'stage=scene_step.*hash=0x[0-9a-f]*' <<<"$from_file" | grep -o 'hash=0x[0-9a-f]*')
f2=$(grep -o 'stage=scene_step floes=[0-9]*' <<<"$from_file")
echo "generated: $h1   from file: $h2   ($f2)"
[[ -n "$h1" && "$h1" == "$h2" ]] || { echo "bench_floe_file: hashes differ"; exit 1; }
[[ "$f2" == "stage=scene_step floes=2000" ]] || { echo "bench_floe_file: wrong floe count from the file"; exit 1; }
