#!/usr/bin/env bash
# Quick start 1: set up, build, run the built-in default scenario (an oblique towing test of a model-scale
# drillship in managed ice, fracture on), then draw the final state and plot the loads.
# Results: ./icetank-out (result.h5, result.xdmf, timeseries.csv, final.png, load plots).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/build.sh" icetank
out="$root/icetank-out"
"$root/build/apps/icetank" run default --out "$out" "$@"
"$root/build/apps/icetank" render "$out/result.h5" --time 1e9 --png "$out/final.png"
/usr/bin/python3 "$root/tools/plot_results.py" "$out/result.h5" --out "$out"
echo "picture of the final state: $out/final.png; load plots and statistics above; data: $out/result.h5"
