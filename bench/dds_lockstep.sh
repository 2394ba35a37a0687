#!/usr/bin/env bash
# Steps per second of the distributed lockstep (uavsim-world + N uavsim-agent
# processes + uavsim-monitor over Fast DDS, fast mode) for N = 2 8 16 32 64
# 128, side by side with the in-process simulator on the same scenario (same
# steps, measured in the same loop), the peak RSS (VmHWM) of each agent
# process, the discovery + join time (first agent started -> the world's
# "run started" log line: every agent joined, assigned, state 0 collected),
# whether the state hash equals the in-process one, agents lost, and the
# load average at the end of each N. Prints medians over REPEATS runs.
#
# Usage: bench/dds_lockstep.sh [BUILD_DIR] [STEPS] [REPEATS]
#   BUILD_DIR  build tree with bin/uavsim-{world,agent,monitor} and cli/uavsim (default build)
#   STEPS      lockstep steps per run (default 2000)
#   REPEATS    runs per N (default 3)
# Environment: NS="2 8 16 32 64 128" agent counts; MONITOR=0 to run without
# the monitor; STEPS_<N> (e.g. STEPS_128=300) overrides STEPS for one N;
# RUN_TIMEOUT_S (default 900) caps one distributed run (reported as
# "timeout"); WORLD_ARGS / AGENT_ARGS / MONITOR_ARGS extra arguments (e.g. a
# delivery mode, `--state-feed agents`);
# DOMAIN_BASE (default 100) and DOMAIN_COUNT (default 4): runs cycle through
# DDS domains DOMAIN_BASE .. DOMAIN_BASE+DOMAIN_COUNT-1; DS=1 starts a Fast
# DDS Discovery Server on 127.0.0.1:DS_PORT (default 11911) for every run
# and makes every process its client (--discovery-server, UDP only);
# PROFILES=FILE gives every process that XML profiles file (--profiles);
# JOIN_TIMEOUT_S (default 120) is the world's join timeout; LOG_DIR=DIR keeps
# every run's logs there (they are deleted otherwise).
set -euo pipefail

ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-$ROOT/build}
STEPS=${2:-2000}
REPEATS=${3:-3}
NS=${NS:-"2 8 16 32 64 128"}
MONITOR=${MONITOR:-1}
DOMAIN_BASE=${DOMAIN_BASE:-100}
DOMAIN_COUNT=${DOMAIN_COUNT:-4}
RUN_TIMEOUT_S=${RUN_TIMEOUT_S:-900}
JOIN_TIMEOUT_S=${JOIN_TIMEOUT_S:-120}
LOG_DIR=${LOG_DIR:-}
read -r -a WORLD_EXTRA <<< "${WORLD_ARGS:-}"
read -r -a AGENT_EXTRA <<< "${AGENT_ARGS:-}"
read -r -a MONITOR_EXTRA <<< "${MONITOR_ARGS:-}"
DS=${DS:-0}
DS_PORT=${DS_PORT:-11911}
COMMON=()
[ "$DS" = 1 ] && COMMON+=(--discovery-server "127.0.0.1:$DS_PORT")
[ -n "${PROFILES:-}" ] && COMMON+=(--profiles "$PROFILES")
BIN=$BUILD/bin
UAVSIM=${UAVSIM:-$BUILD/cli/uavsim}
WORK=$(mktemp -d /tmp/uavsim_bench.XXXXXX)
PIDS=()
cleanup() {
  for p in "${PIDS[@]:-}"; do [ -n "$p" ] && kill -9 "$p" 2>/dev/null || true; done
  if [ -n "$LOG_DIR" ] && [ -f "$WORK/log" ]; then mkdir -p "$LOG_DIR" && cp "$WORK/log" "$LOG_DIR/bench.log"; fi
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

# Removes the Fast DDS files in /dev/shm that the run on domain $1 left (its
# processes have all exited): the domain's ports (7400 + 250 * domain ..
# + 249), and shared-memory segments whose lock file ("_el") nobody holds
# (the rules of cli/shm_cleanup.hpp, which `uavsim run` applies). Killed
# processes leave them behind, and thousands of them slowed later runs.
clean_shm() {
  local lo=$((7400 + 250 * $1)) f p
  for f in /dev/shm/fastrtps_port* /dev/shm/sem.fastrtps_port*; do
    [ -e "$f" ] || continue
    p=${f##*fastrtps_port}; p=${p%%[!0-9]*}
    if [ -n "$p" ] && [ "$p" -ge "$lo" ] && [ "$p" -le $((lo + 249)) ]; then rm -f "$f"; fi
  done
  for f in /dev/shm/fastrtps_[0-9a-f]*_el; do
    [ -e "$f" ] || continue
    if flock -n "$f" true 2>/dev/null; then rm -f "${f%_el}" "$f"; fi
  done
}

median() { sort -g | awk '{ a[NR] = $1 } END { if (NR % 2) print a[(NR + 1) / 2]; else print (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }

# Seconds since midnight of an HH:MM:SS.mmm log time stamp.
secs_of() { awk -F: '{ printf "%.3f", $1 * 3600 + $2 * 60 + $3 }' <<< "$1"; }

printf "%-4s %6s %12s %12s %10s %9s %8s %7s %5s  %s\n" N steps "dds_steps/s" "inproc_st/s" "agent_MB" "max_MB" \
  "join_s" "hash" lost "load(1,5,15)"
d=$DOMAIN_BASE
for n in $NS; do
  steps_var="STEPS_$n"
  steps=${!steps_var:-$STEPS}
  yaml=$WORK/ring$n.yaml
  ring_yaml "$n" "$steps" > "$yaml"
  dds_rates=(); inproc_rates=(); rss_all=(); joins=(); hash_ok=yes; lost_max=0
  for rep in $(seq "$REPEATS"); do
    # In-process reference: wall time of `uavsim run --in-process` (includes
    # process start and scenario load, a few ms).
    t0=$(date +%s.%N)
    ref=$("$UAVSIM" run --in-process "$yaml")
    t1=$(date +%s.%N)
    inproc_rates+=("$(awk -v s="$steps" -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", s / (b - a) }')")
    ref_hash=$(sed -n 's/^state hash:\{0,1\} \([0-9a-f]*\).*/\1/p' <<< "$ref")

    PIDS=()
    mon=0
    rm -f "$WORK/world.log"
    if [ "$DS" = 1 ]; then
      fast-discovery-server -i 0 -l 127.0.0.1 -p "$DS_PORT" >>"$WORK/log" 2>&1 &
      PIDS+=($!)
    fi
    if [ "$MONITOR" = 1 ]; then
      "$BIN/uavsim-monitor" --domain "$d" "${COMMON[@]}" "${MONITOR_EXTRA[@]}" --out "$WORK/rec" --log-level warn \
        2>>"$WORK/log" &
      PIDS+=($!); mon=1
    fi
    agents=()
    t_launch=$(date +%H:%M:%S.%N)
    for i in $(seq "$n"); do
      "$BIN/uavsim-agent" --domain "$d" "${COMMON[@]}" --persist --log-level warn "${AGENT_EXTRA[@]}" 2>>"$WORK/log" &
      agents+=($!); PIDS+=($!)
    done
    out=$(timeout "$RUN_TIMEOUT_S" "$BIN/uavsim-world" "$yaml" --domain "$d" "${COMMON[@]}" --monitors "$mon" --keep-agents \
            --log-level info --join-timeout-s "$JOIN_TIMEOUT_S" "${WORLD_EXTRA[@]}" 2>"$WORK/world.log") || true
    rate=$(sed -n 's/.*steps_per_s=\([0-9.]*\).*/\1/p' <<< "$out")
    if [ -z "$rate" ]; then
      echo "run failed or timed out after ${RUN_TIMEOUT_S} s (N=$n): $out" >&2
      tail -5 "$WORK/world.log" >&2
      rate=0; hash_ok=timeout
    else
      h=$(sed -n 's/.*state_hash=\([0-9a-f]*\).*/\1/p' <<< "$out")
      l=$(sed -n 's/.* lost=\([0-9]*\).*/\1/p' <<< "$out")
      [ "$h" = "$ref_hash" ] || hash_ok=NO
      [ "$l" -gt "$lost_max" ] && lost_max=$l
    fi
    dds_rates+=("$rate")
    started=$(grep -m1 ' started: seed' "$WORK/world.log" | cut -d' ' -f1 || true)
    if [ -n "$started" ]; then
      joins+=("$(awk -v a="$(secs_of "$t_launch")" -v b="$(secs_of "$started")" 'BEGIN { printf "%.2f", b - a }')")
    fi
    cat "$WORK/world.log" >> "$WORK/log"
    # Peak resident set of each agent, read while it is still alive.
    for p in "${agents[@]}"; do
      kb=$(awk '/^VmHWM/ { print $2 }' "/proc/$p/status" 2>/dev/null || true)
      [ -n "$kb" ] && rss_all+=("$kb")
    done
    for p in "${PIDS[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
    for p in "${PIDS[@]}"; do wait "$p" 2>/dev/null || true; done
    PIDS=()
    clean_shm "$d"
    d=$((DOMAIN_BASE + (d - DOMAIN_BASE + 1) % DOMAIN_COUNT))
  done
  dds=$(printf "%s\n" "${dds_rates[@]}" | median)
  inp=$(printf "%s\n" "${inproc_rates[@]}" | median)
  rss=$(printf "%s\n" "${rss_all[@]:-0}" | median)
  rss_max=$(printf "%s\n" "${rss_all[@]:-0}" | sort -g | tail -1)
  join=$(printf "%s\n" "${joins[@]:-0}" | median)
  load=$(awk '{ print $1 "," $2 "," $3 }' /proc/loadavg)
  printf "%-4s %6s %12.1f %12.1f %10.1f %9.1f %8.2f %7s %5s  %s\n" "$n" "$steps" "$dds" "$inp" \
    "$(awk -v k="$rss" 'BEGIN{print k/1024}')" "$(awk -v k="$rss_max" 'BEGIN{print k/1024}')" "$join" "$hash_ok" \
    "$lost_max" "$load"
done
