#!/bin/sh
# Level-ice resistance against Lindqvist (docs/validation.md): runs the two sweeps of scenarios/sweeps/ one
# run at a time at one thread each, then tabulates and plots the comparison.
#
#   tools/validate_lindqvist.sh [BUILD_DIR] [OUT_DIR]      (defaults: build, icetank-out/lindqvist)
#
# Re-running skips finished runs (icetank sweep restarts); delete OUT_DIR to start from scratch.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
out=${2:-icetank-out/lindqvist}
icetank=$build/apps/icetank
[ -x "$icetank" ] || { echo "validate_lindqvist.sh: no $icetank; build first (tools/build.sh)" >&2; exit 2; }
mkdir -p "$out"
export ICETANK_THREADS=1
"$icetank" sweep "$here/scenarios/sweeps/lindqvist_open_water.xml" --out "$out/open_water" --jobs 1 --quiet
"$icetank" sweep "$here/scenarios/sweeps/lindqvist.xml" --out "$out/ice" --jobs 1 --quiet
/usr/bin/python3 "$here/tools/validate_lindqvist.py" "$out/ice" --open-water "$out/open_water" \
  --plot "$out/lindqvist.png" | tee "$out/lindqvist.md"
