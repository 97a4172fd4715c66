#!/usr/bin/env bash
# Load-convergence study of the contact solver (docs/solver.md, "Convergence study"): runs every
# scenarios/sweeps/convergence_*.xml sweep (4 scenarios x {PGS at 3 tolerances, PGS at fixed counts, APGD}
# x 3 seeds) into OUT_DIR/<sweep>/ and prints the tables and the halving criterion.
# Usage: tools/solver_convergence.sh OUT_DIR [JOBS]     (about 45 core-minutes on the 2-core VM)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:?usage: solver_convergence.sh OUT_DIR [JOBS]}"
jobs="${2:-$(nproc)}"
icetank="${ICETANK:-$root/build/apps/icetank}"   # ICETANK=path: a copy, so that a rebuild cannot change a running study
[ -x "$icetank" ] || "$root/tools/build.sh" icetank
mkdir -p "$out"
for sweep in "$root"/scenarios/sweeps/convergence_*.xml; do
  name="$(basename "$sweep" .xml)"
  echo "== $name"
  "$icetank" sweep "$sweep" --out "$out/$name" --jobs "$jobs" --quiet || true   # failures are listed
done
/usr/bin/python3 "$root/tools/solver_convergence.py" "$out"/convergence_*
