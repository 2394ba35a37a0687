#!/usr/bin/env bash
# Swarm scale (issue 11) with real processes on one host, hub delivery (the
# default), the monitor on:
#   hash   N agents of the generated ring_64 (make_scenarios.py --swarm) fly
#          a whole run (240 steps); the world's state hash must equal the
#          in-process run's, 0 agents lost, and the monitor's record must
#          pass `uavsim check` with that hash.
#   kill   N agents of ring_64 while LOAD busy-loop processes compete for the
#          CPU; one agent is SIGKILLed after K steps. Exactly that agent must
#          be declared lost (none of the live, slowed-down ones), and the run
#          must complete. The time from the kill to the world's "declared
#          lost" line and the deadline in force are printed (no timed
#          assertion: under load the deadline is adaptive and bounded by
#          --lost-deadline-max-s and the 30 s participant lease).
#   hash-ds as hash, with a Fast DDS Discovery Server on 127.0.0.1 (port
#          20000 + DOMAIN) and every process its client (--discovery-server,
#          UDP only): the way 128 agent processes run on one host (the
#          shared-memory transport and multicast discovery do not hold 130
#          participants on 2 cores; docs/PERFORMANCE.md). N > 64 flies
#          ring_128.
# Every process is stopped by PID on exit, also on failure; every wait is
# bounded; /dev/shm transport files of the test's domain are removed.
# Usage: swarm_test.sh MODE BIN_DIR UAVSIM SOURCE_DIR DOMAIN OUT_DIR N [LOAD]
set -u
mode=$1 bin=$2 uavsim=$3 src=$4 domain=$5 out=$6 n=$7 load=${8:-0}
discovery=()
log() { echo "swarm_test[$mode]: $*"; }
pids=()
burners=()
servers=()
cleanup() {
  local rc=$? p
  trap - EXIT INT TERM HUP
  for p in "${burners[@]}" "${pids[@]}" "${servers[@]}"; do kill -KILL "$p" 2>/dev/null; done
  for p in "${burners[@]}" "${pids[@]}" "${servers[@]}"; do wait "$p" 2>/dev/null; done
  # Transport files of this domain (ports 7400 + 250 * domain ...) that our killed processes left.
  # One awk over the listing (a sed per file took minutes with a thousand files left in /dev/shm).
  local lo=$((7400 + 250 * domain)) hi=$((7400 + 250 * domain + 249)) f
  for f in $(ls /dev/shm 2>/dev/null | awk -v lo="$lo" -v hi="$hi" '
      match($0, /^(sem\.)?fastrtps_port[0-9]+/) {
        p = substr($0, 1, RLENGTH); sub(/^(sem\.)?fastrtps_port/, "", p)
        if (p + 0 >= lo && p + 0 <= hi) print }'); do
    rm -f "/dev/shm/$f"
  done
  exit "$rc"
}
trap cleanup EXIT
trap 'log "interrupted"; exit 130' INT TERM HUP

# Waits at most $2 s for child $1; sets waited_rc (124 on timeout, the child is killed).
wait_bounded() {
  local pid=$1 limit=$(($2 * 10)) i=0
  while kill -0 "$pid" 2>/dev/null; do
    if [ "$i" -ge "$limit" ]; then kill -KILL "$pid" 2>/dev/null; wait "$pid" 2>/dev/null; waited_rc=124; return; fi
    sleep 0.1
    i=$((i + 1))
  done
  wait "$pid"
  waited_rc=$?
}

rm -rf "$out"
mkdir -p "$out"
python3 "$src/scripts/make_scenarios.py" --swarm "$out" || { log "FAILED: make_scenarios.py --swarm"; exit 1; }
scenario=$out/ring_64.yaml
[ "$n" -le 64 ] || scenario=$out/ring_128.yaml

if [ "$mode" = hash-ds ]; then
  ds_bin=$(command -v fast-discovery-server || true)
  if [ -z "$ds_bin" ]; then
    log "FAILED: fast-discovery-server (Debian fastdds-tools) not found"
    exit 1
  fi
  ds_port=$((20000 + domain))
  "$ds_bin" -i 0 -l 127.0.0.1 -p "$ds_port" >"$out/server.log" 2>&1 &
  servers+=($!)  # stopped by PID on exit, never waited for
  discovery=(--discovery-server "127.0.0.1:$ds_port")
  mode=hash
fi

"$bin/uavsim-monitor" --domain "$domain" "${discovery[@]}" --record "$out/run.db" --log-level info 2>"$out/monitor.log" &
pids+=($!)
agents=()
for i in $(seq "$n"); do
  "$bin/uavsim-agent" --domain "$domain" "${discovery[@]}" --log-level info 2>"$out/agent$i.log" &
  pids+=($!)
  agents+=($!)
done

if [ "$mode" = hash ]; then
  reference=$("$uavsim" run --in-process "$scenario" --seed 1) || { log "FAILED: in-process run"; exit 1; }
  expected=$(echo "$reference" | sed -n 's/^state hash:\{0,1\} \([0-9a-f]*\)$/\1/p')
  "$bin/uavsim-world" "$scenario" --domain "$domain" "${discovery[@]}" --agents "$n" --seed 1 --monitors 1 \
    --join-timeout-s 120 --log-level info >"$out/world.out" 2>"$out/world.log" &
  world=$!
  pids+=($world)
  wait_bounded "$world" 600
  hash=$(sed -n 's/^outcome .*state_hash=\([0-9a-f]*\).*/\1/p' "$out/world.out")
  lost=$(sed -n 's/^outcome .* lost=\([0-9]*\).*/\1/p' "$out/world.out")
  rate=$(sed -n 's/.*steps_per_s=\([0-9.]*\).*/\1/p' "$out/world.out")
  if [ "$waited_rc" != 0 ] || [ "$hash" != "$expected" ] || [ "$lost" != 0 ]; then
    log "FAILED: world exit $waited_rc, state hash '$hash' (in-process $expected), lost '$lost'"
    tail -n 20 "$out/world.log"
    exit 1
  fi
  # The agents exit on the shutdown tick, the monitor after the outcome.
  for p in "${pids[@]}"; do wait_bounded "$p" 20; done
  printf 'state_hash: "%s"\n' "$expected" >"$out/checks.yaml"
  if ! "$uavsim" check "$out/run.db" "$out/checks.yaml" >"$out/check.txt" 2>&1; then
    log "FAILED: the monitor's record does not pass the in-process hash"
    cat "$out/check.txt"
    exit 1
  fi
  log "PASSED: $n agents, state hash $hash = in-process, 0 lost, record checked; $rate steps/s" \
    "(load $(cut -d' ' -f1 /proc/loadavg))"
  exit 0
fi

if [ "$mode" = kill ]; then
  for i in $(seq "$load"); do
    sh -c 'while :; do :; done' &
    burners+=($!)
  done
  "$bin/uavsim-world" "$scenario" --domain "$domain" --agents "$n" --seed 1 --monitors 1 --join-timeout-s 120 \
    --progress --log-level info >"$out/world.out" 2>"$out/world.log" &
  world=$!
  pids+=($world)
  # Kill once the run is 40 steps in.
  for _ in $(seq 1200); do
    k=$(grep '^progress' "$out/world.out" 2>/dev/null | tail -1 | cut -d' ' -f2)
    [ -n "$k" ] && [ "$k" -ge 40 ] && break
    kill -0 "$world" 2>/dev/null || break
    sleep 0.1
  done
  if [ -z "${k:-}" ] || [ "$k" -lt 40 ]; then
    log "FAILED: the run did not reach step 40 within 120 s"
    tail -n 20 "$out/world.log"
    exit 1
  fi
  victim=${agents[0]}
  killed_at=$(date +%s.%N)
  kill -KILL "$victim"
  wait "$victim" 2>/dev/null
  wait_bounded "$world" 600
  for b in "${burners[@]}"; do kill -KILL "$b" 2>/dev/null; wait "$b" 2>/dev/null; done
  burners=()
  lost=$(sed -n 's/^outcome .* lost=\([0-9]*\).*/\1/p' "$out/world.out")
  if [ "$waited_rc" != 0 ] || [ "$lost" != 1 ]; then
    log "FAILED: world exit $waited_rc, lost '$lost' (want exactly 1: the killed agent)"
    grep -E 'declared lost|no state' "$out/world.log" | head
    exit 1
  fi
  # The killed process flew which slot? Its log names it ("assigned slot S").
  slot=$(sed -n 's/.*assigned slot \([0-9]*\) .*/\1/p' "$out/agent1.log" | head -1)
  declared=$(grep -m1 'declared lost' "$out/world.log")
  if ! echo "$declared" | grep -q "agent $slot declared lost"; then
    log "FAILED: the killed agent flew slot '$slot' but the world declared: $declared"
    exit 1
  fi
  at=$(echo "$declared" | cut -d' ' -f1)
  detect=$(awk -v a="$killed_at" -v t="$at" 'BEGIN { split(t, p, ":"); d = p[1] * 3600 + p[2] * 60 + p[3];
    s = a % 86400; printf "%.2f", d - s }')
  deadline=$(grep -m1 "agent $slot: no state" "$out/world.log" | sed -n 's/.* within \([0-9.]*\) s of tick.*/\1/p')
  log "PASSED: $n agents, $load busy loops: only the killed agent (slot $slot) declared lost," \
    "${detect} s after SIGKILL (deadline then ${deadline:-participant gone} s); run completed;" \
    "$(sed -n 's/.*steps_per_s=\([0-9.]*\).*/\1/p' "$out/world.out") steps/s (load $(cut -d' ' -f1 /proc/loadavg))"
  exit 0
fi
log "unknown mode $mode"
exit 2
