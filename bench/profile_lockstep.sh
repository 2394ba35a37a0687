#!/usr/bin/env bash
# Where a distributed lockstep step goes: runs the benchmark ring
# (bench/dds_lockstep.sh's scenario) with N agents, the monitor and the world,
# and while it runs
#   - perf stat (task-clock, context switches, cpu migrations) of every
#     process, summed per role and divided by the steps flown;
#   - perf record -g of the world and of agent 0 (call graphs), reported as
#     the top symbols and the share of CPU per thread name (Fast DDS's
#     receive threads "dds.shm.*", "dds.udp.*", its event thread, the main
#     thread...);
#   - thread counts per process.
# Output in OUT_DIR: stat_*.txt, world.data/agent.data, report_*.txt, summary.txt.
#
# Usage: bench/profile_lockstep.sh N STEPS OUT_DIR [BUILD_DIR]
# Environment: DOMAIN (default 100), WORLD_ARGS / AGENT_ARGS extra arguments;
# DS=1 runs a Discovery Server on 127.0.0.1:DS_PORT (default 11912) and makes
# every process its client (as bench/dds_lockstep.sh).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
N=$1; STEPS=$2; OUT=$3; BUILD=${4:-$ROOT/build}
BIN=$BUILD/bin
DOMAIN=${DOMAIN:-100}
read -r -a WORLD_EXTRA <<< "${WORLD_ARGS:-}"
read -r -a AGENT_EXTRA <<< "${AGENT_ARGS:-}"
mkdir -p "$OUT"
PIDS=()
COMMON=()
if [ "${DS:-0}" = 1 ]; then
  fast-discovery-server -i 0 -l 127.0.0.1 -p "${DS_PORT:-11912}" >"$OUT/server.log" 2>&1 &
  PIDS+=($!)
  COMMON=(--discovery-server "127.0.0.1:${DS_PORT:-11912}")
fi
cleanup() { for p in "${PIDS[@]:-}"; do [ -n "$p" ] && kill -9 "$p" 2>/dev/null || true; done; }
trap cleanup EXIT

awk -v n="$N" -v steps="$STEPS" 'BEGIN {
  pi = atan2(0, -1); r = 5000; v = 18; dt = 0.25;
  printf "name: ring%d\ndt_s: %g\nduration_s: %g\nwaypoint_tolerance_m: 2\nseed: 1\n", n, dt, steps * dt;
  printf "algorithm:\n  preset: interval\nagents:\n";
  for (i = 0; i < n; i++) {
    a = 2 * pi * i / n;
    printf "  - name: R%d\n    radius_m: 2.5\n    speed_mps: %g\n", i, v;
    printf "    position_enu_m: [%.17g, %.17g, 0]\n", r * cos(a), r * sin(a);
    printf "    velocity_enu_mps: [%.17g, %.17g, 0]\n", -v * cos(a), -v * sin(a);
    printf "    waypoints_enu_m: [[%.17g, %.17g, 0]]\n", -r * cos(a), -r * sin(a);
  }
}' > "$OUT/ring.yaml"

"$BIN/uavsim-monitor" --domain "$DOMAIN" "${COMMON[@]}" --out "$OUT/rec" --log-level warn 2>>"$OUT/log" &
MON=$!; PIDS+=($MON)
AGENTS=()
for i in $(seq "$N"); do
  "$BIN/uavsim-agent" --domain "$DOMAIN" "${COMMON[@]}" --log-level warn "${AGENT_EXTRA[@]}" 2>>"$OUT/log" &
  AGENTS+=($!); PIDS+=($!)
done
"$BIN/uavsim-world" "$OUT/ring.yaml" --domain "$DOMAIN" "${COMMON[@]}" --monitors 1 --log-level info --join-timeout-s 120 \
  "${WORLD_EXTRA[@]}" > "$OUT/world.out" 2>"$OUT/world.log" &
WORLD=$!; PIDS+=($WORLD)
# Profile the run only: start once the world logs that the run started.
for _ in $(seq 1200); do grep -q ' started: seed' "$OUT/world.log" && break; sleep 0.1; done
agent_list=$(IFS=,; echo "${AGENTS[*]}")
perf stat -e task-clock,context-switches,cpu-migrations -p "$agent_list" -o "$OUT/stat_agents.txt" &
S1=$!
perf stat -e task-clock,context-switches,cpu-migrations -p "$WORLD" -o "$OUT/stat_world.txt" &
S2=$!
perf stat -e task-clock,context-switches,cpu-migrations -p "$MON" -o "$OUT/stat_monitor.txt" &
S3=$!
perf record -F 1999 -g -p "$WORLD" -o "$OUT/world.data" 2>/dev/null &
R1=$!
perf record -F 1999 -g -p "${AGENTS[0]}" -o "$OUT/agent.data" 2>/dev/null &
R2=$!
threads_agent=$(ls /proc/"${AGENTS[0]}"/task | wc -l)
threads_world=$(ls /proc/"$WORLD"/task | wc -l)
names_agent=$(for t in /proc/"${AGENTS[0]}"/task/*; do cat "$t/comm"; done | sort | uniq -c | tr '\n' ';')
wait "$WORLD" || true
for p in $S1 $S2 $S3 $R1 $R2; do kill -INT "$p" 2>/dev/null || true; done
for p in $S1 $S2 $S3 $R1 $R2; do wait "$p" 2>/dev/null || true; done
steps=$(sed -n 's/.* steps=\([0-9]*\).*/\1/p' "$OUT/world.out")
rate=$(sed -n 's/.*steps_per_s=\([0-9.]*\).*/\1/p' "$OUT/world.out")
{
  echo "N=$N steps=$steps steps_per_s=$rate load=$(cut -d' ' -f1-3 /proc/loadavg)"
  echo "threads: agent $threads_agent, world $threads_world; agent threads by name: $names_agent"
  for role in agents world monitor; do
    awk -v role="$role" -v steps="$steps" '
      /task-clock/ { gsub(",", "", $1); ms = $1 }
      /context-switches/ { gsub(",", "", $1); cs = $1 }
      /cpu-migrations/ { gsub(",", "", $1); mig = $1 }
      END { printf "%-8s cpu %.3f ms/step, context switches %.1f /step, migrations %.1f /step\n", role, ms / steps, cs / steps, mig / steps }' \
      "$OUT/stat_$role.txt"
  done
} > "$OUT/summary.txt"
for who in world agent; do
  perf report -i "$OUT/$who.data" --no-children --sort comm --stdio 2>/dev/null | grep -v '^#' | grep -v '^$' | head -15 \
    > "$OUT/report_${who}_threads.txt" || true
  perf report -i "$OUT/$who.data" --no-children --sort dso,symbol --stdio -g none 2>/dev/null | grep -v '^#' | \
    grep -v '^$' | head -40 > "$OUT/report_${who}_symbols.txt" || true
done
cat "$OUT/summary.txt"
