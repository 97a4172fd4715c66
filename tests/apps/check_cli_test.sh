#!/usr/bin/env bash
# `icetank check` refuses what `run` refuses (issue 15, item 7): each mutated input of the built-in default
# scenario must end `check` with exit 1 and a message naming the element; the unmutated one passes.
# Usage: check_cli_test.sh ICETANK_BINARY
set -uo pipefail
icetank="$1"
fail=0
"$icetank" check default >/dev/null || { echo "FAIL: the built-in default scenario does not pass check"; fail=1; }
while read -r set element; do
  out=$("$icetank" check default --set "$set" 2>&1)
  rc=$?
  if [ $rc -ne 1 ] || ! grep -qF "$element" <<<"$out"; then
    echo "FAIL: check default --set $set: exit $rc, expected 1 and '$element'; got: $out"
    fail=1
  fi
done <<'CASES'
scene/ice/density_kgpm3=1e308 /scenario/scene/ice/density_kgpm3
scene/ice/thickness_m=1e308 /scenario/scene/ice/thickness_m
scene/ice_field/d_min_m=4.9e-324 /scenario/scene/ice_field/d_min_m
scene/vessel/initial_position_m@z=1e308 /scenario/scene/vessel/initial_position_m
scene/vessel/scale=1e308 /scenario/scene/vessel
scene/ice_field/n_ver=1000000 /scenario/scene/ice_field/n_ver
CASES
[ $fail -eq 0 ] && echo "check refuses every mutated input"
exit $fail
