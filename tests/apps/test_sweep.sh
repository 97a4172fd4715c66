#!/bin/bash
# Sweep end to end (docs/sweep.md): six short DP runs of tests/data/sweep/tiny_dp.xml give the same summary,
# bit for bit except the wall times, run serially, two at a time, as Slurm-style tasks and under mpirun with
# 2 and 3 ranks; the run given a negative thickness fails alone; a restarted sweep runs nothing again; bad
# sweep descriptions stop before any run starts; a sweep cut by SIGTERM resumes its runs from checkpoints.
# usage: test_sweep.sh ICETANK_BINARY DATA_DIR WORK_DIR
set -u
ICETANK=$1
DATA=$2
WORK=$3
rm -rf "$WORK"
mkdir -p "$WORK"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }
# summary.csv without its last column (wall_time_s): what must agree bit for bit.
rows() { sed 's/,[^,]*$//' "$1/summary.csv"; }

# ---- bad descriptions: clear error naming file and element, nothing run ----
check_bad() {   # file, expected text in the message
  local out="$WORK/bad_$1"
  "$ICETANK" sweep "$DATA/$1" --out "$out" > "$WORK/bad.log" 2>&1
  local rc=$?
  if [ $rc -eq 0 ]; then fail "$1 was accepted"; return; fi
  if ! grep -q "$DATA/$1" "$WORK/bad.log" || ! grep -q -- "$2" "$WORK/bad.log"; then
    fail "$1: message lacks the file or '$2':"; cat "$WORK/bad.log"; return
  fi
  if ls "$out"/run_* > /dev/null 2>&1; then fail "$1: a run folder was created"; return; fi
  pass "$1 rejected before any run: $(head -1 "$WORK/bad.log")"
}
check_bad bad_unknown_path.xml "thicknes_m"
check_bad bad_empty_range.xml "/sweep/parameter\[1\]/range@step"
check_bad bad_type_mismatch.xml "/sweep/parameter\[1\]"
check_bad bad_mixed_values.xml "'abc' is not a number"

# ---- dry run: lists the runs, runs nothing ----
"$ICETANK" sweep "$DATA/capability.xml" --out "$WORK/dry" --dry-run > "$WORK/dry.log" 2>&1 || fail "dry run failed"
if [ "$(grep -c '^  run_' "$WORK/dry.log")" = 6 ] && grep -q 'run_0004.*rejected before start' "$WORK/dry.log" &&
   ! ls "$WORK/dry"/run_* > /dev/null 2>&1; then pass "dry run lists 6 runs, flags run 4"; else fail "dry run:"; cat "$WORK/dry.log"; fi

# ---- serial ----
"$ICETANK" sweep "$DATA/capability.xml" --out "$WORK/serial" --jobs 1 > "$WORK/serial.log" 2>&1
rc=$?
[ $rc -eq 1 ] || fail "serial sweep with one failing run returned $rc, expected 1"
if [ ! -f "$WORK/serial/summary.csv" ] || [ ! -f "$WORK/serial/summary.h5" ]; then
  fail "no summary"; cat "$WORK/serial.log"; echo "$failures failure(s)"; exit 1
fi
[ "$(wc -l < "$WORK/serial/summary.csv")" = 7 ] || fail "summary.csv should have a header and 6 rows"
status=$(tail -n +2 "$WORK/serial/summary.csv" | cut -d, -f2 | tr '\n' ' ')
if [ "$status" = "0 0 0 0 1 0 " ]; then pass "statuses 0 0 0 0 1 0"; else fail "statuses '$status'"; cat "$WORK/serial.log"; fi
grep -q "thickness" "$WORK/serial/run_0004/FAILED" && pass "run 4 FAILED names the thickness" || fail "run 4 FAILED: $(cat "$WORK/serial/run_0004/FAILED" 2>&1)"
for i in 0 1 2 3 5; do
  [ -f "$WORK/serial/run_000$i/DONE" ] && [ -f "$WORK/serial/run_000$i/result.h5" ] || fail "run $i incomplete"
done
# the seeds follow base_plus_index (base 10)
[ "$(tail -n +2 "$WORK/serial/summary.csv" | cut -d, -f3 | tr '\n' ' ')" = "10 11 12 13 14 15 " ] && pass "seeds 10..15" || fail "seeds"

# ---- restart runs nothing twice ----
stamps() { for i in 0 1 2 3 4 5; do stat -c '%n %.9Y' "$WORK/serial/run_000$i/"{DONE,FAILED} 2>/dev/null; done; }
before=$(stamps)
"$ICETANK" sweep "$DATA/capability.xml" --out "$WORK/serial" --jobs 2 > "$WORK/restart.log" 2>&1
if [ "$before" = "$(stamps)" ] && grep -q "0 to run, 6 complete already" "$WORK/restart.log"; then
  pass "restart ran nothing"; else fail "restart re-ran runs:"; cat "$WORK/restart.log"; fi

# ---- two at a time ----
"$ICETANK" sweep "$DATA/capability.xml" --out "$WORK/jobs2" --jobs 2 > "$WORK/jobs2.log" 2>&1
if [ "$(rows "$WORK/serial")" = "$(rows "$WORK/jobs2")" ]; then pass "--jobs 2 summary equals --jobs 1"; else
  fail "--jobs 2 summary differs"; diff <(rows "$WORK/serial") <(rows "$WORK/jobs2") | head; fi

# ---- Slurm array style: one task per run, then --summary-only ----
for i in 0 1 2; do "$ICETANK" sweep "$DATA/capability.xml" --out "$WORK/tasks" --task $i --quiet > /dev/null 2>&1; done
for i in 3 4 5; do SLURM_ARRAY_TASK_ID=$i "$ICETANK" sweep "$DATA/capability.xml" --out "$WORK/tasks" --quiet > /dev/null 2>&1; done
"$ICETANK" sweep "$DATA/capability.xml" --out "$WORK/tasks" --summary-only > "$WORK/tasks.log" 2>&1
if [ "$(rows "$WORK/serial")" = "$(rows "$WORK/tasks")" ]; then pass "array tasks + --summary-only equal --jobs 1"; else
  fail "array-task summary differs"; diff <(rows "$WORK/serial") <(rows "$WORK/tasks") | head; fi

# ---- MPI ----
if command -v mpirun > /dev/null 2>&1; then
  for k in 2 3; do
    timeout 120 mpirun --allow-run-as-root --oversubscribe -n $k "$ICETANK" sweep "$DATA/capability.xml" --out "$WORK/mpi$k" \
      > "$WORK/mpi$k.log" 2>&1
    if [ "$(rows "$WORK/serial")" = "$(rows "$WORK/mpi$k" 2>/dev/null)" ]; then pass "mpirun -n $k summary equals --jobs 1"; else
      fail "mpirun -n $k summary differs"; tail -20 "$WORK/mpi$k.log"; fi
  done
else
  echo "SKIPPED: mpirun not found, the MPI part of the sweep test did not run"
fi

# ---- a sweep cut by SIGTERM (a job's time limit) resumes its runs from their checkpoints (issue 16) ----
ROOT="$(cd "$DATA/../../.." && pwd)"
cat > "$WORK/resume.xml" <<XML
<?xml version="1.0"?>
<sweep>
  <base>$ROOT/scenarios/xml/default.xml</base>
  <parameter path="simulation/seed"><values>3 4</values></parameter>
  <steps>2500</steps>
  <threads_per_run>1</threads_per_run>
</sweep>
XML
"$ICETANK" sweep "$WORK/resume.xml" --out "$WORK/resume_whole" --jobs 2 > "$WORK/resume_whole.log" 2>&1 ||
  fail "uninterrupted resume sweep failed"
"$ICETANK" sweep "$WORK/resume.xml" --out "$WORK/resume_cut" --jobs 2 > "$WORK/resume_cut.log" 2>&1 &
sweep_pid=$!
for _ in $(seq 1 600); do   # until both runs have written steps (at most 60 s)
  [ -s "$WORK/resume_cut/run_0000/timeseries.csv" ] && [ -s "$WORK/resume_cut/run_0001/timeseries.csv" ] &&
    [ "$(wc -l < "$WORK/resume_cut/run_0001/timeseries.csv")" -gt 300 ] && break
  sleep 0.1
done
kill -TERM $sweep_pid
wait $sweep_pid
rc=$?
if [ $rc -eq 143 ] && [ -f "$WORK/resume_cut/run_0000/checkpoint.ckpt" ] && [ -f "$WORK/resume_cut/run_0001/checkpoint.ckpt" ] &&
   [ ! -f "$WORK/resume_cut/run_0000/DONE" ] && [ ! -f "$WORK/resume_cut/run_0001/FAILED" ]; then
  pass "SIGTERM stops the sweep with exit 143, both runs checkpointed and pending"
else
  fail "SIGTERM'd sweep: exit $rc, folders: $(ls "$WORK/resume_cut"/run_000*)"; cat "$WORK/resume_cut.log"
fi
"$ICETANK" sweep "$WORK/resume.xml" --out "$WORK/resume_cut" --jobs 2 > "$WORK/resume_again.log" 2>&1 ||
  fail "resumed sweep failed: $(cat "$WORK/resume_again.log")"
if grep -q "resumed from .* at step" "$WORK/resume_cut/run_0000/log.txt" &&
   grep -q "resumed from .* at step" "$WORK/resume_cut/run_0001/log.txt"; then
  pass "the restarted sweep continued both runs from their checkpoints"
else fail "runs did not resume from checkpoints: $(cat "$WORK/resume_cut"/run_000*/log.txt)"; fi
if [ "$(rows "$WORK/resume_whole")" = "$(rows "$WORK/resume_cut")" ]; then pass "resumed sweep summary equals the uninterrupted one"
else fail "resumed sweep summary differs"; diff <(rows "$WORK/resume_whole") <(rows "$WORK/resume_cut") | head; fi

# ---- capability plot from the summary (Debian python3-h5py + matplotlib) ----
if /usr/bin/python3 -c "import h5py, matplotlib" > /dev/null 2>&1; then
  /usr/bin/python3 "$(dirname "$0")/../../tools/plot_capability.py" "$WORK/serial/summary.h5" --out "$WORK/capability.png" \
    > "$WORK/plot.log" 2>&1
  if grep -q "5 of 6 runs plotted" "$WORK/plot.log" && [ -s "$WORK/capability.png" ]; then pass "capability plot of the 5 good runs"
  else fail "plot_capability:"; cat "$WORK/plot.log"; fi
else
  echo "SKIPPED: /usr/bin/python3 lacks h5py or matplotlib, the capability plot was not drawn"
fi

echo "$failures failure(s)"
[ $failures -eq 0 ]
