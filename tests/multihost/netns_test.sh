#!/usr/bin/env bash
# A distributed run across routed subnets, emulated with network namespaces:
#
#            h1 10.231.1.2 (agent)
#             |
#   h0 ------ r ------ h2 10.231.2.2 (agent)        r: router namespace,
#   10.231.0.2 |                                    10.231.N.1 on each link,
#   (world,   h3 10.231.3.2 (agent)                 IP forwarding on
#    monitor,                                       no multicast routing
#    discovery server)
#
# Every host namespace is on a /24 of its own behind the router, so multicast
# discovery cannot cross (a control run without multi-host discovery must
# fail to gather its agents). The scenario then runs
#   1. with the Discovery Server (fast-discovery-server in h0, UDP only),
#   2. with initial peers (every host's address),
# and each time the world's state hash must equal the in-process run's (and
# the golden hash of CHECKS), the monitor's SQLite record must pass
# `uavsim check DB CHECKS` (its states came over the routed network), and no
# shared-memory transport file of the run's domain may appear in /dev/shm
# (the multi-host profiles are UDP only).
#
# Needs root (ip netns); without it the test is skipped (exit 77). Every
# namespace, process and /dev/shm file it made is removed on exit, also on
# failure or interruption. Every wait is bounded.
# Usage: netns_test.sh BIN_DIR UAVSIM SOURCE_DIR SCENARIO_NAME FIRST_DOMAIN OUT_DIR
#   SCENARIO_NAME: config/scenarios/NAME.yaml, checked with config/checks/NAME.yaml
#   if that exists (else with a checks file holding the in-process hash); its
#   agents are spread round-robin over h1..h3
#   ring_64 and ring_128 (not in config/scenarios) are generated into OUT_DIR
#   by scripts/make_scenarios.py --swarm
#   domains FIRST_DOMAIN (discovery server), +1 (initial peers), +2 (control)
# Environment: MODES (default "control ds peers") the runs to make, in that
# order; JOIN_TIMEOUT_S (default 30) the world's join timeout and
# RUN_TIMEOUT_S (default 60) the bound on one run's world (a 128-agent run
# takes longer); LOG_LEVEL (default info) the nodes' log level (debug logs
# every participant discovered, left or dropped).
set -u
log_level=${LOG_LEVEL:-info}
bin=$1 uavsim=$2 src=$3 name=$4 domain0=$5 out=$6
modes=${MODES:-control ds peers}
join_timeout_s=${JOIN_TIMEOUT_S:-30}
run_timeout_s=${RUN_TIMEOUT_S:-60}
scenario=$src/config/scenarios/$name.yaml
checks=$src/config/checks/$name.yaml
ds_profile=$src/config/dds/uavsim_discovery_server.xml
SKIP=77
net=10.231                     # 10.231.0.0/22 exists only inside our namespaces
ds_port=11811

log() { echo "netns_test: $*"; }

if [ "$(id -u)" -ne 0 ]; then
  log "SKIPPED: creating network namespaces needs root (running as uid $(id -u))"
  exit $SKIP
fi
if ! command -v ip >/dev/null 2>&1; then
  log "SKIPPED: the ip command (iproute2) is not installed"
  exit $SKIP
fi
ds_bin=$(command -v fast-discovery-server || true)
if [ -z "$ds_bin" ]; then
  log "FAILED: fast-discovery-server (Debian fastdds-tools) not found"
  exit 1
fi

prefix="uvmh${domain0}-$$"
namespaces=()
pids=()
shm_before=$(mktemp)
ls /dev/shm >"$shm_before" 2>/dev/null

# Stops our processes by PID (TERM, then KILL after 3 s), deletes our
# namespaces (and with them the veth links), and removes the /dev/shm files
# our processes left: data-sharing segments carrying their pids and
# transport files of our domains.
cleanup() {
  local rc=$? pid i alive
  trap - EXIT INT TERM HUP
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null; done
  for i in $(seq 30); do
    alive=0
    for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null && alive=1; done
    [ "$alive" -eq 0 ] && break
    sleep 0.1
  done
  for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null; wait "$pid" 2>/dev/null; done
  for ns in "${namespaces[@]}"; do ip netns del "$ns" 2>/dev/null; done
  clean_shm
  rm -f "$shm_before"
  exit "$rc"
}
trap cleanup EXIT
trap 'log "interrupted"; exit 130' INT TERM HUP

# Fast DDS files in /dev/shm that appeared since the start.
new_shm_files() {
  ls /dev/shm 2>/dev/null | grep -E '^(sem\.)?(fastrtps_|fast_datasharing_)' | grep -vxF -f "$shm_before"
}

port_range_of_domain() { echo $((7400 + 250 * $1)) $((7400 + 250 * $1 + 249)); }

# Transport (shared-memory port) files of domain $1 that appeared.
shm_port_files_of_domain() {
  local lo hi f p
  read -r lo hi < <(port_range_of_domain "$1")
  for f in $(new_shm_files); do
    p=$(echo "$f" | sed -n 's/^\(sem\.\)\{0,1\}fastrtps_port\([0-9]*\).*/\2/p')
    [ -n "$p" ] && [ "$p" -ge "$lo" ] && [ "$p" -le "$hi" ] && echo "$f"
  done
}

clean_shm() {
  local f b4 b5 owner pid d
  for f in $(new_shm_files); do
    case "$f" in
      fast_datasharing_*)
        # bytes 4-5 of the GUID prefix: the creator's pid, little endian
        b4=$(echo "$f" | cut -d_ -f3 | cut -d. -f5)
        b5=$(echo "$f" | cut -d_ -f3 | cut -d. -f6)
        [ -n "$b4" ] && [ -n "$b5" ] || continue
        owner=$((16#$b5 * 256 + 16#$b4))
        for pid in "${pids[@]}"; do
          [ $((pid & 0xffff)) -eq "$owner" ] && rm -f "/dev/shm/$f"
        done
        ;;
    esac
  done
  for d in "$domain0" $((domain0 + 1)) $((domain0 + 2)); do
    for f in $(shm_port_files_of_domain "$d"); do rm -f "/dev/shm/$f"; done
  done
}

# Waits at most $2 seconds for our child $1 and sets $waited_rc to its exit
# code, 124 on timeout (the process is then killed). Not in a $(...): a
# subshell cannot wait for this shell's children.
wait_bounded() {
  local pid=$1 limit=$(($2 * 10)) n=0
  while kill -0 "$pid" 2>/dev/null; do
    if [ "$n" -ge "$limit" ]; then
      kill -TERM "$pid" 2>/dev/null
      sleep 1
      kill -KILL "$pid" 2>/dev/null
      wait "$pid" 2>/dev/null
      waited_rc=124
      return
    fi
    sleep 0.1
    n=$((n + 1))
  done
  wait "$pid"
  waited_rc=$?
}

# --- the topology ---------------------------------------------------------
# Namespaces of an earlier run of this test that was killed before its
# cleanup (e.g. by a ctest timeout): named after this test's domain and a pid
# that no longer runs.
for ns in $(ip netns list 2>/dev/null | awk '{print $1}' | grep -E "^uvmh${domain0}-[0-9]+-" || true); do
  old_pid=$(echo "$ns" | cut -d- -f2)
  if ! kill -0 "$old_pid" 2>/dev/null; then
    log "removing namespace $ns left by an earlier run (pid $old_pid)"
    ip netns del "$ns" 2>/dev/null
  fi
done
# Probe what the topology needs (namespaces, a veth pair between two of
# them, IP forwarding): lacking any of these rights is a skip, not a failure.
probe() {
  local err
  if ! err=$(ip netns add "$prefix-pa" 2>&1); then echo "ip netns add: $err"; return 1; fi
  if ! err=$(ip netns add "$prefix-pb" 2>&1); then echo "ip netns add: $err"; return 1; fi
  if ! err=$(ip link add p0 netns "$prefix-pa" type veth peer name p1 netns "$prefix-pb" 2>&1); then
    echo "ip link add type veth: $err"
    return 1
  fi
  if ! err=$(ip netns exec "$prefix-pa" sysctl -q -w net.ipv4.ip_forward=1 2>&1); then
    echo "sysctl net.ipv4.ip_forward in a namespace: $err"
    return 1
  fi
}
probe_error=$(probe)
probe_rc=$?
ip netns del "$prefix-pa" 2>/dev/null
ip netns del "$prefix-pb" 2>/dev/null
if [ "$probe_rc" -ne 0 ]; then
  log "SKIPPED: no rights to build a namespace topology here ($probe_error)"
  exit $SKIP
fi

router="$prefix-r"
hosts=("$prefix-h0" "$prefix-h1" "$prefix-h2" "$prefix-h3")
setup_topology() {
  ip netns add "$router" || return 1
  namespaces+=("$router")
  ip -n "$router" link set lo up || return 1
  ip netns exec "$router" sysctl -q -w net.ipv4.ip_forward=1 || return 1
  local i
  for i in 0 1 2 3; do
    ip netns add "${hosts[$i]}" || return 1
    namespaces+=("${hosts[$i]}")
    ip -n "${hosts[$i]}" link set lo up || return 1
    ip link add "v$i" netns "$router" type veth peer name eth0 netns "${hosts[$i]}" || return 1
    ip -n "$router" addr add "$net.$i.1/24" dev "v$i" || return 1
    ip -n "$router" link set "v$i" up || return 1
    ip -n "${hosts[$i]}" addr add "$net.$i.2/24" dev eth0 || return 1
    ip -n "${hosts[$i]}" link set eth0 up || return 1
    ip -n "${hosts[$i]}" route add default via "$net.$i.1" || return 1
  done
}
if ! setup_topology; then
  log "FAILED: could not build the namespace topology"
  exit 1
fi
log "topology: router $router, hosts ${hosts[*]} on $net.0-3.0/24"
world_host=${hosts[0]}
world_addr=$net.0.2
all_addrs="$net.0.2,$net.1.2,$net.2.2,$net.3.2"

# --- the reference ------------------------------------------------------
mkdir -p "$out"
if [ ! -f "$scenario" ] && { [ "$name" = ring_64 ] || [ "$name" = ring_128 ]; }; then
  mkdir -p "$out/scenarios"
  python3 "$src/scripts/make_scenarios.py" --swarm "$out/scenarios" >/dev/null || {
    log "FAILED: make_scenarios.py --swarm"
    exit 1
  }
  scenario=$out/scenarios/$name.yaml
fi
reference=$("$uavsim" run --in-process "$scenario" --seed 1)
expected=$(echo "$reference" | sed -n 's/^state hash: \([0-9a-f]*\)$/\1/p')
agents=$(echo "$reference" | sed -n 's/^scenario .*, \([0-9]*\) agents$/\1/p')
if [ -z "$expected" ] || [ -z "$agents" ]; then
  log "FAILED: no state hash or agent count from the in-process run of $scenario"
  exit 1
fi
if [ -f "$checks" ]; then
  golden=$(sed -n 's/^state_hash: *"\([0-9a-f]*\)".*/\1/p' "$checks")
  log "$agents agents; in-process state hash '$expected', golden (checks) '$golden'"
  if [ "$expected" != "$golden" ]; then
    log "FAILED: the in-process run's state hash is not the golden one"
    exit 1
  fi
else
  checks=$out/checks_$name.yaml
  # no_collision only where the in-process run has none (ring_128 has one).
  if echo "$reference" | grep -qx 'collisions: 0'; then
    printf 'state_hash: "%s"\nno_collision: true\n' "$expected" >"$checks"
  else
    printf 'state_hash: "%s"\n' "$expected" >"$checks"
  fi
  log "$agents agents; in-process state hash '$expected' (no golden checks file: checking the record against it)"
fi

# run NAME DOMAIN JOIN_TIMEOUT_S DISCOVERY_ARGS...: starts the monitor and
# the world in h0 and the agents round-robin in h1..h3, waits (bounded) for the
# world, and leaves its exit code in $world_rc, its state hash in $hash.
# After a world that did not run (control), the others are stopped at once.
run() {
  local name=$1 domain=$2 join_timeout=$3
  shift 3
  local dir="$out/$name" i agent_pids=() pid
  rm -rf "$dir"
  mkdir -p "$dir"
  ip netns exec "$world_host" "$bin/uavsim-monitor" --domain "$domain" "$@" --record "$dir/run.db" \
    --out "$dir/out" --log-level "$log_level" >"$dir/monitor.log" 2>&1 &
  pids+=($!)
  local monitor_pid=$!
  for i in $(seq "$agents"); do
    ip netns exec "${hosts[$((1 + (i - 1) % 3))]}" "$bin/uavsim-agent" --domain "$domain" "$@" \
      --log-level "$log_level" >"$dir/agent$i.log" 2>&1 &
    pids+=($!)
    agent_pids+=($!)
  done
  ip netns exec "$world_host" "$bin/uavsim-world" "$scenario" --domain "$domain" "$@" --seed 1 \
    --agents "$agents" --monitors 1 --join-timeout-s "$join_timeout" --log-level "$log_level" \
    >"$dir/world.out" 2>"$dir/world.log" &
  pids+=($!)
  local world_pid=$!
  # Every 2 s while the world lives: the sockets that dropped datagrams.
  (while kill -0 "$world_pid" 2>/dev/null; do
    udp_drop_sockets >"$dir/udp_drops.tmp" && mv "$dir/udp_drops.tmp" "$dir/udp_drops.txt"
    sleep 2
  done) &
  local sampler_pid=$!
  pids+=($sampler_pid)
  wait_bounded "$world_pid" "$run_timeout_s"
  world_rc=$waited_rc
  wait_bounded "$sampler_pid" 5
  if [ -s "$dir/udp_drops.txt" ]; then
    log "$name: UDP sockets that dropped datagrams for a full receive buffer (last sample while the world ran):"
    cat "$dir/udp_drops.txt"
  fi
  hash=$(sed -n 's/^outcome .*state_hash=\([0-9a-f]*\).*/\1/p' "$dir/world.out")
  if [ "$world_rc" != 0 ]; then
    for pid in "${agent_pids[@]}" "$monitor_pid"; do kill -TERM "$pid" 2>/dev/null; done
  fi
  # Agents get the shutdown tick and the monitor leaves after the outcome:
  # all of them within 10 s together, else they are killed.
  local n=0 alive
  while [ "$n" -lt 100 ]; do
    alive=0
    for pid in "${agent_pids[@]}" "$monitor_pid"; do kill -0 "$pid" 2>/dev/null && alive=1; done
    [ "$alive" -eq 0 ] && break
    sleep 0.1
    n=$((n + 1))
  done
  for pid in "${agent_pids[@]}" "$monitor_pid"; do
    if kill -0 "$pid" 2>/dev/null; then
      log "$name: process $pid did not exit within 10 s after the world (killed)"
      kill -KILL "$pid" 2>/dev/null
    fi
    wait "$pid" 2>/dev/null
  done
}

# The world's and the monitor's logs, then those of the agents that did not
# end on the world's shutdown command or logged a warning or error (at most
# 12 of them: with 128 agents the full set would bury the world's log), then
# how many agents logged nothing of note.
show_logs() {
  local dir=$out/$1 f shown=0 quiet=0
  for f in "$dir"/world.log "$dir"/world.out "$dir"/monitor.log; do
    [ -f "$f" ] || continue
    echo "----- $f"
    tail -n 40 "$f"
  done
  for f in "$dir"/agent*.log; do
    [ -f "$f" ] || continue
    if grep -q "shutdown command" "$f" && ! grep -qE " (warning|error|critical) " "$f"; then
      quiet=$((quiet + 1))
      continue
    fi
    shown=$((shown + 1))
    [ "$shown" -gt 12 ] && continue
    echo "----- $f"
    tail -n 15 "$f"
  done
  [ "$shown" -gt 12 ] && echo "----- ... and $((shown - 12)) more agent logs like these"
  echo "----- $quiet agent logs end on the shutdown command without a warning"
}

# Seconds between the world's "waiting for" and "started" log lines.
join_time() {
  awk '/waiting for/ && !a { a = $1 } / started: / && !b { b = $1 }
       function sec(t, p) { split(t, p, ":"); return p[1] * 3600 + p[2] * 60 + p[3] }
       END { if (a && b) printf "%.2f", sec(b) - sec(a); else printf "?" }' "$1"
}

# UDP datagrams each host namespace dropped for a full socket receive buffer
# (RcvbufErrors of /proc/net/snmp, counted since the namespace was made): a
# discovery message dropped here can let a participant's lease lapse.
udp_drops() {
  local h out=""
  for h in "${hosts[@]}"; do
    out+=" ${h##*-} $(ip netns exec "$h" awk '/^Udp:/ { if (!n) { for (i = 1; i <= NF; i++) c[$i] = i; n = 1 }
      else print $c["RcvbufErrors"] }' /proc/net/snmp)"
  done
  echo "${out# }"
}

# The UDP sockets of the host namespaces that dropped datagrams (ss -uanmp:
# process, local port, receive buffer size, drops), while the processes live.
udp_drop_sockets() {
  local h
  for h in "${hosts[@]}"; do
    ip netns exec "$h" ss -uanmp 2>/dev/null | awk -v h="${h##*-}" '
      /^UNCONN/ { addr = $4; proc = $NF; next }
      /skmem:/ { if (match($0, /,d[0-9]+\)/)) { d = substr($0, RSTART + 2, RLENGTH - 3)
                   if (d > 0) { match($0, /rb[0-9]+/); print "  " h " " addr " " proc " " substr($0, RSTART, RLENGTH) " drops " d } } }'
  done
}

failures=0
check_run() {
  local name=$1 domain=$2 leaked
  log "$name: UDP receive-buffer drops so far per host: $(udp_drops)"
  if [ "$world_rc" != 0 ] || [ "$hash" != "$expected" ]; then
    log "FAILED: $name: world exit $world_rc, state hash '$hash' (want $expected)"
    show_logs "$name"
    failures=$((failures + 1))
    return
  fi
  if ! "$uavsim" check "$out/$name/run.db" "$checks" >"$out/$name/check.txt" 2>&1; then
    log "FAILED: $name: the monitor's record does not pass $checks"
    cat "$out/$name/check.txt"
    failures=$((failures + 1))
    return
  fi
  leaked=$(shm_port_files_of_domain "$domain")
  if [ -n "$leaked" ]; then
    log "FAILED: $name: shared-memory transport files of domain $domain appeared: $leaked"
    failures=$((failures + 1))
    return
  fi
  log "PASSED: $name: state hash $hash = in-process, record checks pass, no shared-memory transport;" \
    "$(join_time "$out/$name/world.log") s from the world's start to its run's start (discovery and join)," \
    "$(sed -n 's/.* wall (\([0-9.]*\) steps\/s).*/\1/p' "$out/$name/world.log") steps/s"
}

has_mode() { case " $modes " in *" $1 "*) return 0 ;; esac; return 1; }
t0=$(date +%s.%N) t1=$t0 t2=$t0 t3=$t0 t4=$t0

# 0. Control: default discovery (multicast) must not cross the router.
if has_mode control; then
run control $((domain0 + 2)) 5
if [ "$world_rc" != 4 ]; then
  log "FAILED: control run without multi-host discovery: world exit $world_rc (want 4: agents cannot join" \
    "across the router), so the topology does not separate the hosts"
  show_logs control
  failures=$((failures + 1))
else
  log "PASSED: control: without multi-host discovery the agents cannot join (world exit 4)"
fi
fi

# 1. Discovery Server in h0, UDP only, listening on every address of h0 (as
#    in docker/compose.yaml); the clients are given h0's address.
if has_mode ds; then
ip netns exec "$world_host" "$ds_bin" -i 0 -p "$ds_port" \
  -x "$ds_profile" >"$out/discovery_server.log" 2>&1 &
ds_pid=$!
pids+=($ds_pid)
t1=$(date +%s.%N)
run discovery_server "$domain0" "$join_timeout_s" --discovery-server "$world_addr:$ds_port"
t2=$(date +%s.%N)
check_run discovery_server "$domain0"
kill -TERM "$ds_pid" 2>/dev/null
wait_bounded "$ds_pid" 5
fi

# 2. Initial peers: every host's address.
if has_mode peers; then
t3=$(date +%s.%N)
run initial_peers $((domain0 + 1)) "$join_timeout_s" --peers "$all_addrs"
t4=$(date +%s.%N)
check_run initial_peers $((domain0 + 1))
fi

elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", b - a }'; }
log "wall time: control $(elapsed "$t0" "$t1") s, discovery server run $(elapsed "$t1" "$t2") s," \
  "initial peers run $(elapsed "$t3" "$t4") s (each including process start-up and exit)"
if [ "$failures" -ne 0 ]; then
  log "$failures failure(s)"
  exit 1
fi
log "all passed"
exit 0
