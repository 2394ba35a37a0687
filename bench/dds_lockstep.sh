#!/usr/bin/env bash
# Steps per second of the distributed lockstep (uavsim-world + N uavsim-agent
# processes + uavsim-monitor over Fast DDS, fast mode) for N = 2 4 8 16, side
# by side with the in-process simulator on the same scenario, and the peak
# RSS (VmHWM) of each agent process. Prints medians over REPEATS runs.
#
# Usage: bench/dds_lockstep.sh [BUILD_DIR] [STEPS] [REPEATS]
#   BUILD_DIR  build tree with bin/uavsim-{world,agent,monitor} and cli/uavsim (default build-dds)
#   STEPS      lockstep steps per run (default 2000)
#   REPEATS    runs per N (default 3)
# Environment: NS="2 4 8 16" agent counts; MONITOR=0 to run without the monitor;
# DOMAIN_BASE (default 100, outside the tests' domains 180..232) first DDS domain id used.
set -euo pipefail

ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-$ROOT/build-dds}
STEPS=${2:-2000}
REPEATS=${3:-3}
NS=${NS:-"2 4 8 16"}
MONITOR=${MONITOR:-1}
DOMAIN_BASE=${DOMAIN_BASE:-100}
BIN=$BUILD/bin
UAVSIM=${UAVSIM:-$BUILD/cli/uavsim}
WORK=$(mktemp -d /tmp/uavsim_bench.XXXXXX)
PIDS=()
cleanup() {
  for p in "${PIDS[@]:-}"; do [ -n "$p" ] && kill -9 "$p" 2>/dev/null || true; done
  rm -rf "$WORK"
}
trap cleanup EXIT

# A ring of N agents 5 km from the centre, each flying to the opposite side:
# nobody arrives within STEPS steps, so every agent is active at every step.
ring_yaml() {
  local n=$1 steps=$2
  awk -v n="$n" -v steps="$steps" 'BEGIN {
    pi = atan2(0, -1); r = 5000; v = 18; dt = 0.25;
    printf "name: ring%d\ndescription: \"benchmark ring of %d agents\"\n", n, n;
    printf "dt_s: %g\nduration_s: %g\nwaypoint_tolerance_m: 2\nseed: 1\n", dt, steps * dt;
    printf "algorithm:\n  preset: interval\nagents:\n";
    for (i = 0; i < n; i++) {
      a = 2 * pi * i / n;
      printf "  - name: R%d\n    radius_m: 2.5\n    speed_mps: %g\n", i, v;
      printf "    position_enu_m: [%.17g, %.17g, 0]\n", r * cos(a), r * sin(a);
      printf "    velocity_enu_mps: [%.17g, %.17g, 0]\n", -v * cos(a), -v * sin(a);
      printf "    waypoints_enu_m: [[%.17g, %.17g, 0]]\n", -r * cos(a), -r * sin(a);
    }
  }'
}

median() { sort -g | awk '{ a[NR] = $1 } END { if (NR % 2) print a[(NR + 1) / 2]; else print (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }

printf "%-4s %14s %14s %12s %12s\n" N "dds_steps/s" "inproc_steps/s" "agent_MB" "max_agent_MB"
d=$DOMAIN_BASE
for n in $NS; do
  yaml=$WORK/ring$n.yaml
  ring_yaml "$n" "$STEPS" > "$yaml"
  dds_rates=(); inproc_rates=(); rss_all=()
  for rep in $(seq "$REPEATS"); do
    # In-process reference: wall time of `uavsim run --in-process` (includes
    # process start and scenario load, a few ms).
    t0=$(date +%s.%N)
    "$UAVSIM" run --in-process "$yaml" > /dev/null
    t1=$(date +%s.%N)
    inproc_rates+=("$(awk -v s="$STEPS" -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", s / (b - a) }')")

    PIDS=()
    mon=0
    if [ "$MONITOR" = 1 ]; then
      "$BIN/uavsim-monitor" --domain "$d" --out "$WORK/rec" --log-level warn 2>>"$WORK/log" &
      PIDS+=($!); mon=1
    fi
    agents=()
    for i in $(seq "$n"); do
      "$BIN/uavsim-agent" --domain "$d" --persist --log-level warn 2>>"$WORK/log" &
      agents+=($!); PIDS+=($!)
    done
    out=$("$BIN/uavsim-world" "$yaml" --domain "$d" --monitors "$mon" --keep-agents --log-level warn 2>>"$WORK/log")
    rate=$(sed -n 's/.*steps_per_s=\([0-9.]*\).*/\1/p' <<< "$out")
    [ -n "$rate" ] || { echo "run failed (N=$n): $out" >&2; tail -20 "$WORK/log" >&2; exit 1; }
    dds_rates+=("$rate")
    # Peak resident set of each agent, read while it is still alive.
    for p in "${agents[@]}"; do
      kb=$(awk '/^VmHWM/ { print $2 }' "/proc/$p/status")
      rss_all+=("$kb")
    done
    for p in "${PIDS[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
    for p in "${PIDS[@]}"; do wait "$p" 2>/dev/null || true; done
    PIDS=()
    d=$((d + 1))
  done
  dds=$(printf "%s\n" "${dds_rates[@]}" | median)
  inp=$(printf "%s\n" "${inproc_rates[@]}" | median)
  rss=$(printf "%s\n" "${rss_all[@]}" | median)
  rss_max=$(printf "%s\n" "${rss_all[@]}" | sort -g | tail -1)
  printf "%-4s %14.1f %14.1f %12.1f %12.1f\n" "$n" "$dds" "$inp" "$(awk -v k="$rss" 'BEGIN{print k/1024}')" \
    "$(awk -v k="$rss_max" 'BEGIN{print k/1024}')"
done
