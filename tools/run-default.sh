#!/usr/bin/env bash
# Quick start 1: set up, build, and run the built-in default scenario (results in ./icetank-out).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/build.sh"
"$root/build/apps/icetank" run default --out "$root/icetank-out" "$@"
