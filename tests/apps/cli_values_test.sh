#!/bin/bash
# Command-line values (issue 15, item 8): every numeric option of every sub-command is read by one strict
# parser (apps/cli_values.hpp). A value with junk after it, out of its range or too large for 64 bits is
# refused with exit status 2 and a message naming the option, the value and the accepted range, before
# anything runs; `--out /` and an --out that is a file are refused too; an accepted --steps N runs N steps.
# usage: cli_values_test.sh ICETANK_BINARY WORK_DIR
set -u
ICETANK=$1
WORK=$2
rm -rf "$WORK"
mkdir -p "$WORK"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }

refused() {   # expected text, then the icetank arguments
  local want="$1"; shift
  "$ICETANK" "$@" > "$WORK/out.log" 2>&1
  local rc=$?
  if [ $rc -ne 2 ]; then fail "icetank $* gave exit status $rc, expected 2:"; cat "$WORK/out.log"; return; fi
  if ! grep -qF -- "$want" "$WORK/out.log"; then fail "icetank $*: message lacks '$want':"; cat "$WORK/out.log"; return; fi
  if grep -q "stoll\|stoi\|stoull" "$WORK/out.log"; then fail "icetank $*: bare library message"; return; fi
  pass "icetank $* -> $(head -1 "$WORK/out.log")"
}

range_steps="expected an integer in [1, 1000000000]"
refused "--steps '-5' is out of range; $range_steps" run default --steps -5
refused "--steps '0' is out of range; $range_steps" run default --steps 0
refused "--steps '3x' is not an integer; $range_steps" run default --steps 3x
refused "--steps '1e3' is not an integer" run default --steps 1e3
refused "--steps '' is not an integer" run default --steps ""
refused "--steps '99999999999999999999999' is out of range" run default --steps 99999999999999999999999
refused "--steps '1000000001' is out of range" run default --steps 1000000001
refused "--steps needs a value" run default --steps
refused "--threads '-1' is out of range; expected an integer in [0, 4096]" run default --threads -1
refused "--threads '4097' is out of range" run default --threads 4097
refused "--threads '2.5' is not an integer" run default --threads 2.5
refused "is the filesystem root" run default --out /
refused "is the filesystem root" run default --out /tmp/..
touch "$WORK/a_file"
refused "exists and is not a directory" run default --out "$WORK/a_file"
refused "--threads 'two' is not an integer" field default --threads two
refused "--seed '-1' is out of range; expected an integer in [0, 18446744073709551615]" field default --seed -1
refused "--seed '18446744073709551616' is out of range" field default --seed 18446744073709551616
refused "--threads '-1' is out of range" info --threads -1
refused "--every '0' is out of range" render r.h5 --every 0 --png x.png
refused "--every '2.5' is not an integer" render r.h5 --every 2.5 --png x.png
refused "--width '7' is out of range; expected an integer in [8, 20000]" render r.h5 --width 7 --time 0 --png x.png
refused "--time 'abc' is not a finite number" render r.h5 --time abc --png x.png
refused "--time 'nan' is not a finite number" render r.h5 --time nan --png x.png
refused "--speed-max '0' is out of range; expected a finite number > 0" render r.h5 --time 0 --speed-max 0 --png x.png
refused "--port '70000' is out of range; expected an integer in [0, 65535]" view r.h5 --port 70000
refused "--port '-1' is out of range" view r.h5 --port -1
refused "--port '80a' is not an integer" view r.h5 --port 80a
refused "--max-seconds '0' is out of range" view r.h5 --max-seconds 0
refused "--jobs '0' is out of range; expected an integer in [1, 4096]" sweep s.xml --out "$WORK/s" --jobs 0
refused "--jobs '5000' is out of range" sweep s.xml --out "$WORK/s" --jobs 5000
refused "--task '-1' is out of range" sweep s.xml --out "$WORK/s" --task -1
refused "--task '1x' is not an integer" sweep s.xml --out "$WORK/s" --task 1x
refused "is the filesystem root" sweep s.xml --out /
SLURM_ARRAY_TASK_ID=abc refused "SLURM_ARRAY_TASK_ID 'abc' is not an integer" sweep s.xml --out "$WORK/s"
refused "--scale '0' is out of range; expected a finite number > 0" mesh inspect m.obj --scale 0
refused "--scale 'inf' is not a finite number" mesh inspect m.obj --scale inf
refused "--length_m '1x' is not a finite number" mesh hull box --length_m 1x --out "$WORK/h"

# An accepted value is used as given: --steps 3 runs exactly 3 steps.
if "$ICETANK" run default --steps 3 --threads 1 --out "$WORK/run3" --quiet > "$WORK/run3.log" 2>&1 &&
   grep -q "default — 3 steps of" "$WORK/run3.log"; then pass "--steps 3 runs 3 steps"
else fail "--steps 3:"; cat "$WORK/run3.log"; fi

echo "$failures failure(s)"
[ "$failures" -eq 0 ]
