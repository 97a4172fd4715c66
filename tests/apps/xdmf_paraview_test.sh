#!/bin/bash
# The XDMF file opened by a real reader (issue 17, item 1): ParaView's pvpython reads result.xmf of a short
# default run and finds the floes, the vessel and the tank at two times, the vessel moved by the tow.
# Skipped (exit 77) without pvpython (Debian's paraview and python3-paraview, about 100 MB of packages):
# tools/test.sh installs them (tools/install-deps.sh --tests), so CI runs it; a plain build may not have them.
# usage: xdmf_paraview_test.sh ICETANK_BINARY SOURCE_DIR WORK_DIR
set -u
ICETANK=$1
SRC=$2
WORK=$3
if ! command -v pvpython > /dev/null; then
  echo "SKIP: pvpython not installed (Debian packages paraview python3-paraview)"
  exit 77
fi
rm -rf "$WORK"
mkdir -p "$WORK"
# The default scenario with a snapshot every 10 steps, 30 steps: snapshots at t = 0, 0.1, 0.2, 0.3 s.
sed 's|<snapshot_interval_steps>50</snapshot_interval_steps>|<snapshot_interval_steps>10</snapshot_interval_steps>|' \
  "$SRC/scenarios/xml/default.xml" > "$WORK/scenario.xml"
"$ICETANK" run "$WORK/scenario.xml" --steps 30 --out "$WORK/out" --quiet > "$WORK/run.log" 2>&1 ||
  { cat "$WORK/run.log"; exit 1; }
# pvpython wants a writable home for its settings and no display for reading.
HOME="$WORK" pvpython --force-offscreen-rendering "$SRC/tests/apps/xdmf_paraview_read.py" "$WORK/out/result.xmf"
