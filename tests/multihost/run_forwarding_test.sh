#!/usr/bin/env bash
# `uavsim run` forwards the multi-host discovery options to its children:
# S2 on this host with --peers 127.0.0.1 (domain D) and with a Discovery
# Server on 127.0.0.1 (domain D+1) must give the golden state hash, and no
# shared-memory transport file of either domain may appear in /dev/shm (the
# children used the UDP-only profiles, so they got the option). Bad
# addresses exit 2 with a message naming them, before any run starts.
# Usage: run_forwarding_test.sh UAVSIM BIN_DIR SOURCE_DIR DOMAIN OUT_DIR
set -u
uavsim=$1 bin=$2 src=$3 domain=$4 out=$5
scenario=$src/config/scenarios/s2_head_on.yaml
golden=$(sed -n 's/^state_hash: *"\([0-9a-f]*\)".*/\1/p' "$src/config/checks/s2_head_on.yaml")
ds_port=$((11900 + domain))   # a port of our own (domains are per developer)
mkdir -p "$out"
ds_pid=""
run_pid=""
cleanup() {
  local rc=$?
  for p in $run_pid $ds_pid; do kill -TERM "$p" 2>/dev/null; done
  sleep 0.5
  for p in $run_pid $ds_pid; do kill -KILL "$p" 2>/dev/null; wait "$p" 2>/dev/null; done
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT TERM HUP

shm_files_of_domain() {
  # One awk pass: /dev/shm may hold thousands of files of other processes.
  ls /dev/shm 2>/dev/null | awk -v lo=$((7400 + 250 * $1)) -v hi=$((7400 + 250 * $1 + 249)) '{
    s = $0; sub(/^sem\./, "", s)
    if (s !~ /^fastrtps_port[0-9]/) next
    p = s; sub(/^fastrtps_port/, "", p); sub(/[^0-9].*$/, "", p)
    if (p + 0 >= lo && p + 0 <= hi) print $0
  }'
}

# run_bounded NAME DOMAIN ARGS...: uavsim run, at most 60 s; sets $rc, $hash.
run_bounded() {
  local name=$1 d=$2 n=0
  shift 2
  "$uavsim" run "$scenario" --seed 1 --domain "$d" --out "$out/$name" "$@" >"$out/$name.out" 2>"$out/$name.err" &
  run_pid=$!
  while kill -0 "$run_pid" 2>/dev/null && [ "$n" -lt 600 ]; do sleep 0.1; n=$((n + 1)); done
  if kill -0 "$run_pid" 2>/dev/null; then
    echo "$name: uavsim run still running after 60 s: stopping it"
    kill -TERM "$run_pid"; sleep 5; kill -KILL "$run_pid" 2>/dev/null
  fi
  wait "$run_pid"
  rc=$?
  run_pid=""
  hash=$(sed -n 's/^state hash: \([0-9a-f]*\)$/\1/p' "$out/$name.out")
}

failures=0
check() {
  local name=$1 d=$2 leaked
  leaked=$(shm_files_of_domain "$d")
  if [ "$rc" -ne 0 ] || [ "$hash" != "$golden" ]; then
    echo "FAILED: $name: uavsim run exited $rc, state hash '$hash' (want $golden)"
    cat "$out/$name.err"
    failures=$((failures + 1))
  elif [ -n "$leaked" ]; then
    echo "FAILED: $name: shared-memory transport files of domain $d appeared: $leaked"
    failures=$((failures + 1))
  else
    echo "PASSED: $name: state hash $hash, UDP only"
  fi
}

before=$(shm_files_of_domain "$domain"; shm_files_of_domain $((domain + 1)))
if [ -n "$before" ]; then
  echo "FAILED: transport files of domains $domain/$((domain + 1)) exist before the test: $before"
  exit 1
fi

# expect_usage_error NAME NEEDLE COMMAND...: exit 2 and NEEDLE on stderr.
expect_usage_error() {
  local name=$1 needle=$2 rc
  shift 2
  timeout 30 "$@" >"$out/$name.out" 2>"$out/$name.err" </dev/null
  rc=$?
  if [ "$rc" -ne 2 ] || ! grep -qF -- "$needle" "$out/$name.err"; then
    echo "FAILED: $name: exit $rc (want 2), stderr:"
    cat "$out/$name.err"
    failures=$((failures + 1))
  else
    echo "PASSED: $name: exit 2, $(grep -F -- "$needle" "$out/$name.err" | head -n 1)"
  fi
}
expect_usage_error run_bad_peer '"10.0.0.300" is not an IPv4 address' \
  "$uavsim" run "$scenario" --domain "$domain" --peers 127.0.0.1,10.0.0.300
expect_usage_error agent_both 'excludes' \
  "$bin/uavsim-agent" --domain "$domain" --peers 127.0.0.1 --discovery-server 127.0.0.1
expect_usage_error agent_unresolvable 'cannot resolve host name "no-such-host.invalid"' \
  "$bin/uavsim-agent" --domain "$domain" --discovery-server no-such-host.invalid:11811

run_bounded peers "$domain" --peers 127.0.0.1
check peers "$domain"

fast-discovery-server -i 0 -l 127.0.0.1 -p "$ds_port" -x "$src/config/dds/uavsim_discovery_server.xml" \
  >"$out/discovery_server.log" 2>&1 &
ds_pid=$!
run_bounded discovery_server $((domain + 1)) --discovery-server "127.0.0.1:$ds_port"
check discovery_server $((domain + 1))
[ "$failures" -eq 0 ]
