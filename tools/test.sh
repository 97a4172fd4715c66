#!/usr/bin/env bash
# Quick start 2: set up, build, and run every test (CTest runs each suite at 1 and 2 threads).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/install-deps.sh" --tests   # the test-only readers (ffprobe, pvpython); build.sh adds the rest
"$root/tools/build.sh"
cd "$root/build"
ctest --output-on-failure -j "${ICETANK_TEST_JOBS:-2}" "$@"
