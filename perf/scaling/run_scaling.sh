#!/usr/bin/env bash
# Scaling sweep (issue 7): the whole step on the benchmark scene (perf/scaling/scene_step_bench:
# makeBenchmarkField(N, 0.75, 5, 20, 1.0) + box vessel at 1 m/s, dt 0.01 s, 10 PGS iterations) for
# N = 10^3 .. 10^6 floes at 1 and 2 threads, one process per (N, threads) so that the peak RSS (from
# /usr/bin/time -v) is that run's own. Prints one line per run and the least-squares exponent b of
# ms_per_step ~ N^b (log-log fit) per thread count, and the 2-thread parallel efficiency per N.
#
#   perf/scaling/run_scaling.sh BUILD_DIR [--sizes "1000 10000 100000 1000000"] [--steps S] [--threads "1 2"]
#
# On a loaded shared machine wall time also counts waiting: cpu_ms_per_step is printed next to it.
set -euo pipefail
build="${1:?usage: run_scaling.sh BUILD_DIR [--sizes LIST] [--steps S] [--threads LIST]}"
shift
sizes="1000 10000 100000 1000000" steps=3 threads="1 2"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --sizes) sizes="$2"; shift ;;
    --steps) steps="$2"; shift ;;
    --threads) threads="$2"; shift ;;
    *) echo "run_scaling: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
exe="$build/perf/scene_step_bench"
[[ -x "$exe" ]] || { echo "run_scaling: $exe not found (build the scene_step_bench target)" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "run_scaling: /usr/bin/time not installed (apt-get install time)" >&2; exit 2; }
work="$(mktemp -d "${TMPDIR:-/tmp}/icetank_scaling.XXXXXX")"
trap 'rm -rf "$work"' EXIT

echo "# $(date -u +%FT%TZ) $(nproc) cores, load average: $(cut -d' ' -f1-3 /proc/loadavg)"
results="$work/results.txt"
: > "$results"
for n in $sizes; do
  for t in $threads; do
    ok=0
    for try in 1 2; do   # one retry: a loaded shared machine occasionally kills a run
      if ICETANK_THREADS=$t /usr/bin/time -v "$exe" --floes "$n" --steps "$steps" --warmup 1 --only-threads "$t" \
           > "$work/out.txt" 2> "$work/time.txt" && grep -q '^stage=scene_step' "$work/out.txt"; then ok=1; break; fi
    done
    [[ $ok -eq 1 ]] || { echo "run_scaling: N=$n T=$t failed"; head -3 "$work/time.txt"; continue; }
    line=$(grep '^stage=scene_step' "$work/out.txt")
    ms=$(sed 's/.* ms_per_step=\([0-9.e+-]*\).*/\1/' <<< "$line")
    cpu=$(sed 's/.*cpu_ms_per_step=\([0-9.e+-]*\).*/\1/' <<< "$line")
    bpf=$(sed 's/.*bytes_per_floe=\([0-9]*\).*/\1/' <<< "$line")
    contacts=$(sed 's/.*contacts=\([0-9]*\).*/\1/' <<< "$line")
    rss_kb=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$work/time.txt")
    wall=$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$work/time.txt")
    printf "scaling floes=%s threads=%s steps=%s ms_per_step=%s cpu_ms_per_step=%s contacts=%s world_bytes_per_floe=%s peak_rss_MiB=%.1f peak_rss_bytes_per_floe=%.0f process_wall=%s\n" \
      "$n" "$t" "$steps" "$ms" "$cpu" "$contacts" "$bpf" "$(echo "$rss_kb / 1024" | bc -l)" "$(echo "$rss_kb * 1024 / $n" | bc -l)" "$wall"
    echo "$n $t $ms $cpu" >> "$results"
    grep '^stage=' "$work/out.txt" | grep -v scene_step | sed "s/^/  /"
  done
done
# log-log least squares per thread count: b = cov(log N, log ms) / var(log N), on wall and on CPU time
awk '{ t = $2; n[t] += 1; x = log($1); y = log($3); z = log($4)
       sx[t] += x; sy[t] += y; sz[t] += z; sxx[t] += x * x; sxy[t] += x * y; sxz[t] += x * z; ms[$1 " " t] = $3 }
  END {
    for (t in n) if (n[t] >= 2) {
      d = n[t] * sxx[t] - sx[t] * sx[t]
      printf "fit threads=%s points=%d exponent_wall_time_vs_N=%.3f exponent_cpu_time_vs_N=%.3f\n", t, n[t],
             (n[t] * sxy[t] - sx[t] * sy[t]) / d, (n[t] * sxz[t] - sx[t] * sz[t]) / d
    }
    for (k in ms) { split(k, p, " "); if (p[2] == 2 && ((p[1] " 1") in ms))
      printf "efficiency floes=%s speedup_2_threads=%.3f parallel_efficiency=%.3f\n", p[1], ms[p[1] " 1"] / ms[k], ms[p[1] " 1"] / ms[k] / 2 }
  }' "$results" | sort
