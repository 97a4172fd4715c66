#!/bin/bash
# Command-line habits (issue 17, item 6): `icetank help [CMD]`, `icetank CMD --help` and `--version` print on
# stdout with exit status 0; a mistyped command or option is refused with exit status 2 and a "did you mean"
# on stderr; `icetank run` writes plain progress lines, no carriage returns, when stdout is a file.
# usage: cli_help_test.sh ICETANK_BINARY WORK_DIR
set -u
ICETANK=$1
WORK=$2
rm -rf "$WORK"
mkdir -p "$WORK"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }

# helps WANT ARGS...: exit 0, WANT on stdout, nothing on stderr.
helps() {
  local want="$1"; shift
  "$ICETANK" "$@" > "$WORK/out" 2> "$WORK/err"
  local rc=$?
  if [ $rc -ne 0 ]; then fail "icetank $*: exit $rc, expected 0"; return; fi
  if ! grep -qF -- "$want" "$WORK/out"; then fail "icetank $*: stdout lacks '$want'"; cat "$WORK/out"; return; fi
  if [ -s "$WORK/err" ]; then fail "icetank $*: wrote to stderr"; cat "$WORK/err"; return; fi
  pass "icetank $* -> $(head -1 "$WORK/out")"
}

# refused WANT ARGS...: exit 2, WANT on stderr, nothing on stdout.
refused() {
  local want="$1"; shift
  "$ICETANK" "$@" > "$WORK/out" 2> "$WORK/err"
  local rc=$?
  if [ $rc -ne 2 ]; then fail "icetank $*: exit $rc, expected 2"; cat "$WORK/err"; return; fi
  if ! grep -qF -- "$want" "$WORK/err"; then fail "icetank $*: stderr lacks '$want'"; cat "$WORK/err"; return; fi
  if [ -s "$WORK/out" ]; then fail "icetank $*: wrote to stdout"; return; fi
  pass "icetank $* -> $(head -1 "$WORK/err")"
}

helps "usage: icetank COMMAND" help
helps "usage: icetank COMMAND" --help
helps "usage: icetank COMMAND" -h
for cmd in run check info mesh field render view sweep scale help; do
  helps "usage: icetank $cmd" help "$cmd"
  helps "usage: icetank $cmd" "$cmd" --help
  helps "usage: icetank $cmd" "$cmd" -h
done
helps "--threads N" run default --help          # --help wins wherever it stands, before anything runs
helps "usage: icetank mesh" mesh hull box --help
"$ICETANK" --version > "$WORK/out" 2>&1
if [ $? -eq 0 ] && grep -qE "^icetank [0-9]+\.[0-9]+" "$WORK/out"; then pass "--version -> $(cat "$WORK/out")"
else fail "--version:"; cat "$WORK/out"; fi

refused "unknown command 'rnu'; did you mean 'run'?" rnu default
refused "unknown command 'chek'; did you mean 'check'?" chek default
refused "unknown command 'help me'" help "help me"
refused "unknown command 'frobnicate'" frobnicate
if grep -q "did you mean" "$WORK/err"; then fail "frobnicate got a suggestion"; fi
refused "unknown option '--thread'; did you mean '--threads'?" run default --thread 2
refused "unknown option '--step'; did you mean '--steps'?" run default --step 2
refused "unknown option '--colour'; did you mean '--color'?" render r.h5 --colour id
refused "unknown option '--prot'; did you mean '--port'?" view r.h5 --prot 80
refused "unknown option '--sed'; did you mean '--seed'?" field default --sed 1
refused "unknown option '--job'; did you mean '--jobs'?" sweep s.xml --out "$WORK/s" --job 2
refused "unknown option '--treads'; did you mean '--threads'?" info --treads 1
refused "unknown option '--sett'; did you mean '--set'?" check default --sett a=b
refused "unknown option '--scael'; did you mean '--scale'?" mesh inspect m.obj --scael 2
refused "unknown option '--zzzzzz'" run default --zzzzzz
refused "--threads 'abc' is not an integer; expected an integer in [0, 4096]" run default --threads abc
refused "--set needs a value" check default --set
refused "--set expects PATH=VALUE" run default --set novalue
refused "--set cannot change a restarted run" run --restart "$WORK/none.ckpt" --set output/digits=3
refused "--color wants generation, speed or id, got 'red'" render r.h5 --time 0 --png x.png --color red
refused "usage: icetank COMMAND" # no command at all

# Progress to a file: plain lines ending in newlines, the last at 100 %.
if "$ICETANK" run default --steps 20 --threads 1 --out "$WORK/run" > "$WORK/run.log" 2>&1; then
  if grep -q $'\r' "$WORK/run.log"; then fail "progress to a file holds carriage returns"
  elif ! grep -qE "^100 %  t = " "$WORK/run.log"; then fail "no plain 100 % line:"; cat "$WORK/run.log"
  else pass "progress to a file: $(grep -cE '^ *[0-9]+ %  t = ' "$WORK/run.log") plain lines"; fi
else fail "run default --steps 20:"; cat "$WORK/run.log"; fi

# run --set: an override reaches the run (its element is in the result), a wrong element is an input error.
if "$ICETANK" run default --steps 5 --threads 1 --quiet --out "$WORK/set" --set output/vessel_contacts_every_step=true \
    > "$WORK/set.log" 2>&1 && h5ls "$WORK/set/result.h5/vessel_contacts" | grep -q "^offset"; then
  pass "run --set output/vessel_contacts_every_step=true writes /vessel_contacts"
else fail "run --set did not reach the run:"; cat "$WORK/set.log"; fi
"$ICETANK" run default --steps 5 --quiet --out "$WORK/set2" --set scene/ice/thicknes_m=1 > "$WORK/out" 2> "$WORK/err"
if [ $? -eq 1 ] && grep -q "thicknes_m" "$WORK/err"; then pass "run --set with a wrong element: exit 1, $(head -1 "$WORK/err")"
else fail "run --set scene/ice/thicknes_m=1 was not refused with exit 1"; cat "$WORK/err"; fi

echo "$failures failure(s)"
[ "$failures" -eq 0 ]
