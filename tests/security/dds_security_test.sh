#!/usr/bin/env bash
# DDS-Security integration tests (real processes, S2 seed 1):
#
#   hash   `uavsim run --secure DIR` gives the golden state hash of
#          config/checks/s2_head_on.yaml, and so do world, monitor and two
#          agents started by hand with identities agent-0 and agent-1; a bad
#          --secure directory or an
#          unknown --identity is a configuration error (exit 2); the
#          permissions refuse an agent a tick writer and a monitor a state
#          writer.
#   rogue  while a secured run flies, four rogue participants sit on its
#          domain: one with a certificate of another CA, one self-signed, one
#          without security, and one with a real agent certificate but forged
#          permissions (granting ticks, signed by another permissions CA) that
#          writes shutdown ticks (in a second run: see the note there).
#          None of them matches any endpoint, sees a tick,
#          an assignment or a state, and the run's hash is unchanged. Control:
#          the same rogue without security on an unsecured run is matched and
#          gets ticks or an assignment (so the check can fail).
#   wire   secured and unsecured runs over UDP only (no shared memory, no
#          data-sharing), captured with tcpdump: the unsecured capture shows
#          the scenario name, a scenario key, a topic and a type name; the
#          secured one shows none of them (and has the golden hash too), but
#          for the topic names in the signed permissions documents of the
#          authentication handshake, which the specification leaves plaintext.
#          Skipped (exit 77) without root or tcpdump.
#
# Usage: dds_security_test.sh MODE BIN_DIR UAVSIM ROGUE SOURCE_DIR WORK_DIR DOMAIN DOMAIN2
# Every wait is bounded; processes are stopped by PID; the work directory is
# removed at the start of the test (keep it afterwards to look at the logs).
set -u
mode=$1 bin=$2 uavsim=$3 rogue=$4 src=$5 work=$6 domain=$7 domain2=$8
scenario="$src/config/scenarios/s2_head_on.yaml"
golden=$(sed -n 's/^state_hash: *"\{0,1\}\([0-9a-f]*\)"\{0,1\}.*/\1/p' "$src/config/checks/s2_head_on.yaml")
run_timeout_s=90

fail() { echo "FAIL: $*" >&2; exit 1; }
[ -n "$golden" ] || fail "no state_hash in config/checks/s2_head_on.yaml"

rm -rf "$work"
mkdir -p "$work"
pids=()
cleanup() {
  for p in "${pids[@]:-}"; do
    [ -n "$p" ] && kill -TERM "$p" 2>/dev/null
  done
  sleep 0.5
  for p in "${pids[@]:-}"; do
    [ -n "$p" ] && kill -KILL "$p" 2>/dev/null
  done
}
trap cleanup EXIT

make_security() {  # OUTDIR [N_AGENTS]
  "$src/scripts/make-security.sh" "$@" >"$1.log" 2>&1 || { cat "$1.log" >&2; fail "make-security.sh $1"; }
}

# Waits for PID at most SECONDS (tenths polled); 0 if it exited, 1 if not.
wait_pid() {
  local pid=$1 limit=$(($2 * 10)) n=0
  while kill -0 "$pid" 2>/dev/null; do
    [ "$n" -ge "$limit" ] && return 1
    sleep 0.1
    n=$((n + 1))
  done
  return 0
}

# uavsim run SCENARIO ARGS... with a bounded wait; output in $work/$1.out.
# Sets $hash to the state hash it printed; returns uavsim's exit code.
run_uavsim() {
  local name=$1
  shift
  hash=""
  "$uavsim" run "$scenario" --seed 1 --out "$work/out-$name" "$@" >"$work/$name.out" 2>"$work/$name.err" &
  local pid=$!
  pids+=("$pid")
  if ! wait_pid "$pid" "$run_timeout_s"; then
    echo "uavsim run $name still running after $run_timeout_s s: stopping it" >&2
    kill -TERM "$pid" 2>/dev/null
    wait_pid "$pid" 5 || kill -KILL "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
    cat "$work/$name.err" >&2
    return 1
  fi
  wait "$pid"
  local rc=$?
  hash=$(sed -n 's/^state hash: //p' "$work/$name.out")
  return $rc
}

expect_hash() {  # name hash rc
  if [ "$3" -ne 0 ]; then
    cat "$work/$1.out" "$work/$1.err" >&2
    fail "$1: uavsim run exited $3"
  fi
  [ "$2" = "$golden" ] || { cat "$work/$1.out" >&2; fail "$1: state hash '$2', golden $golden"; }
  grep -q " 0 lost" "$work/$1.out" || { cat "$work/$1.out" >&2; fail "$1: an agent was lost"; }
  echo "$1: state hash $2 = golden, 0 lost"
}

case "$mode" in
hash)
  make_security "$work/sec" 2
  # A secured start whose join never arrives (Fast DDS 2.9 resends a lost
  # authentication handshake message a bounded number of times; once in a
  # full parallel ctest run on 2 cores one agent's handshake with the world
  # never completed within the 30 s join) is an availability failure, not a
  # wrong result: reported and retried, at most three attempts. The hash of
  # the run that completes is strict.
  attempt=1
  until run_uavsim "secure-$attempt" --secure "$work/sec" --domain "$domain" --join-timeout-s 30; do
    grep -qE "join timeout|not every process joined" "$work/secure-$attempt.err" ||
      { cat "$work/secure-$attempt.out" "$work/secure-$attempt.err" >&2; fail "secure-$attempt: uavsim run failed after the join"; }
    echo "NOTE: secured run attempt $attempt did not complete its join:"
    grep -E "join timeout|not every process" "$work/secure-$attempt.err" | sed 's/^/NOTE:   /'
    [ "$attempt" -ge 3 ] && { cat "$work/secure-$attempt.err" >&2; fail "the secured run did not complete in $attempt attempts"; }
    attempt=$((attempt + 1))
  done
  expect_hash "secure-$attempt" "$hash" 0
  # By hand, each agent with a key of its own (agent-0, agent-1), over UDP
  # only (nothing left in /dev/shm).
  python3 "$src/tests/security/udp_only_profiles.py" "$src/config/dds/uavsim_profiles.xml" "$work/udp.xml" \
    >/dev/null || fail "udp-only profiles"
  common=(--domain "$domain2" --profiles "$work/udp.xml" --secure "$work/sec")
  "$bin/uavsim-monitor" "${common[@]}" --out "$work/out-hand" >"$work/hand-monitor.log" 2>&1 &
  mon=$!
  pids+=("$mon")
  "$bin/uavsim-agent" "${common[@]}" --identity agent-0 >"$work/hand-agent-0.log" 2>&1 &
  a0=$!
  pids+=("$a0")
  "$bin/uavsim-agent" "${common[@]}" --identity agent-1 >"$work/hand-agent-1.log" 2>&1 &
  a1=$!
  pids+=("$a1")
  "$bin/uavsim-world" "${common[@]}" "$scenario" --monitors 1 --join-timeout-s 30 >"$work/hand-world.out" \
    2>"$work/hand-world.err" &
  w=$!
  pids+=("$w")
  wait_pid "$w" "$run_timeout_s" || fail "uavsim-world by hand still running after $run_timeout_s s"
  wait "$w"
  rc=$?
  for p in $mon $a0 $a1; do wait_pid "$p" 10 || fail "process $p still running after the world's shutdown"; done
  h=$(sed -n 's/.*state_hash=\([0-9a-f]*\).*/\1/p' "$work/hand-world.out")
  [ "$rc" -eq 0 ] && [ "$h" = "$golden" ] ||
    { cat "$work/hand-world.err" >&2; fail "by hand: world exit $rc, state hash '$h' (golden $golden)"; }
  grep -q "identity 'agent-0'" "$work/hand-agent-0.log" && grep -q "identity 'agent-1'" "$work/hand-agent-1.log" ||
    fail "by hand: the agents did not use their own identities"
  echo "by hand, identities world, monitor, agent-0, agent-1: state hash $h = golden"
  # Configuration errors: exit 2 before any participant, naming the problem.
  mkdir -p "$work/empty"
  "$bin/uavsim-world" "$scenario" --domain "$domain" --secure "$work/empty" >"$work/bad1.out" 2>&1
  rc=$?
  [ "$rc" -eq 2 ] || { cat "$work/bad1.out" >&2; fail "world with an empty --secure dir exited $rc, not 2"; }
  grep -q "no identity 'world'" "$work/bad1.out" || { cat "$work/bad1.out" >&2; fail "no clear message"; }
  "$bin/uavsim-agent" --domain "$domain" --secure "$work/sec" --identity nobody >"$work/bad2.out" 2>&1
  rc=$?
  [ "$rc" -eq 2 ] || { cat "$work/bad2.out" >&2; fail "agent with --identity nobody exited $rc, not 2"; }
  grep -q "no identity 'nobody'" "$work/bad2.out" || { cat "$work/bad2.out" >&2; fail "no clear message"; }
  "$bin/uavsim-agent" --domain "$domain" --secure "$work/sec" --identity ../sec/agent >"$work/bad3.out" 2>&1
  rc=$?
  [ "$rc" -eq 2 ] || { cat "$work/bad3.out" >&2; fail "agent with --identity ../sec/agent exited $rc, not 2"; }
  "$bin/uavsim-agent" --domain "$domain" --identity agent >"$work/bad4.out" 2>&1
  rc=$?
  [ "$rc" -eq 2 ] || { cat "$work/bad4.out" >&2; fail "--identity without --secure exited $rc, not 2"; }
  echo "bad --secure / --identity: exit 2 with a message naming the problem"
  # Access-Permissions: an agent may not write ticks, a monitor not states.
  "$rogue" --domain "$domain" --secure "$work/sec" --identity agent --tick-writer --duration-s 1 \
    >"$work/deny-agent.out" 2>&1
  rc=$?
  [ "$rc" -eq 3 ] && grep -q "rogue: denied: create_datawriter(uavsim/tick)" "$work/deny-agent.out" ||
    { cat "$work/deny-agent.out" >&2; fail "identity agent could create a tick writer (exit $rc)"; }
  "$rogue" --domain "$domain" --secure "$work/sec" --identity monitor --duration-s 1 >"$work/deny-monitor.out" 2>&1
  rc=$?
  [ "$rc" -eq 3 ] && grep -q "rogue: denied: create_datawriter(uavsim/state)" "$work/deny-monitor.out" ||
    { cat "$work/deny-monitor.out" >&2; fail "identity monitor could create a state writer (exit $rc)"; }
  echo "permissions: identity agent may not write uavsim/tick, identity monitor may not write uavsim/state"
  ;;

rogue)
  make_security "$work/sec" 1
  make_security "$work/other"   # same identity names, another CA
  # Self-signed: its own certificate is its CA (locally valid, trusted by no one).
  cp -r "$work/other" "$work/selfsigned"
  openssl ecparam -name prime256v1 -genkey -noout -out "$work/selfsigned/agent/key.pem" 2>/dev/null
  openssl req -new -x509 -sha256 -days 30 -key "$work/selfsigned/agent/key.pem" -subj "/O=uavsim/CN=agent" \
    -out "$work/selfsigned/agent/cert.pem" || fail "self-signed certificate"
  cp "$work/selfsigned/agent/cert.pem" "$work/selfsigned/identity_ca.pem"
  # Forged permissions: the real `agent` certificate and key (a stolen agent
  # key), with permissions that also grant tick and assign, signed by another
  # permissions CA (it writes shutdown ticks).
  fid=${FORGED_ID:-agent-0}
  mkdir -p "$work/forged/$fid"
  cp "$work/sec/identity_ca.pem" "$work/forged/"
  cp "$work/sec/$fid/cert.pem" "$work/sec/$fid/key.pem" "$work/forged/$fid/"
  cp "$work/other/permissions_ca.pem" "$work/other/governance.p7s" "$work/forged/"
  sed 's|<publish><topics>|<publish><topics><topic>uavsim/tick</topic><topic>uavsim/assign</topic>|' \
    "$work/sec/$fid/permissions.xml" >"$work/forged/$fid/permissions.xml"
  grep -q "uavsim/tick</topic><topic>uavsim/assign" "$work/forged/$fid/permissions.xml" || fail "forged permissions"
  openssl smime -sign -text -in "$work/forged/$fid/permissions.xml" -out "$work/forged/$fid/permissions.p7s" \
    -signer "$work/other/permissions_ca.pem" -inkey "$work/other/private/permissions_ca.key" || fail "forged signature"
  # Rogues over UDP only, so that they leave nothing in /dev/shm.
  python3 "$src/tests/security/udp_only_profiles.py" "$src/config/dds/uavsim_profiles.xml" "$work/udp.xml" \
    >/dev/null || fail "udp-only profiles"
  start_rogue() {  # name domain args...
    local name=$1 d=$2
    shift 2
    "$rogue" --domain "$d" --profiles "$work/udp.xml" --duration-s 120 "$@" >"$work/rogue-$name.out" \
      2>"$work/rogue-$name.err" &
    pids+=("$!")
    eval "rogue_pid_$name=$!"
  }
  stop_rogues() {  # names...: stop them, check each report: nothing reached
    local name p rc report key v
    for name in "$@"; do
      eval "p=\$rogue_pid_$name"
      kill -TERM "$p" 2>/dev/null
      wait_pid "$p" 10 || fail "rogue $name did not stop"
      wait "$p"
      rc=$?
      report=$(grep '^rogue:' "$work/rogue-$name.out")
      [ "$rc" -eq 0 ] && [ -n "$report" ] || { cat "$work/rogue-$name.err" >&2; fail "rogue $name exited $rc"; }
      echo "rogue $name: $report"
      for key in ticks assigns_to_me assigns_seen states_seen join_writer state_writer tick_reader assign_reader \
        state_reader; do
        v=$(echo "$report" | sed -n "s/.* $key=\([0-9-]*\).*/\1/p")
        [ "$v" = "0" ] || fail "rogue $name: $key=$v (expected 0: it reached the secured run)"
      done
      v=$(echo "$report" | sed -n 's/.* states_written=\([0-9]*\).*/\1/p')
      [ "${v:-0}" -gt 0 ] || fail "rogue $name wrote no states (the test would prove nothing)"
    done
  }
  # 1. No valid certificate: the run is untouched (strict).
  start_rogue other "$domain" --secure "$work/other" --identity agent
  start_rogue selfsigned "$domain" --secure "$work/selfsigned" --identity agent
  start_rogue plain "$domain"
  sleep 1
  # A run that does not complete (a join or state 0 that never arrives: seen
  # about once in 15 runs on a loaded machine, with the rogues' failing
  # handshakes going on) is an availability failure, not an injection: it is
  # reported and retried (twice: in a full parallel ctest run on 2 cores both
  # of two attempts once timed out waiting for the monitor's join). The
  # rogues' reports below are strict.
  attempt=1
  until run_uavsim "secure-$attempt" --secure "$work/sec" --domain "$domain" --join-timeout-s 30 -v; do
    echo "NOTE: secured run attempt $attempt with rogues present did not complete:"
    grep -E "join timeout|sent no state 0" "$work/secure-$attempt.err" | sed 's/^/NOTE:   /'
    [ "$attempt" -ge 3 ] && fail "the secured run did not complete in $attempt attempts"
    attempt=$((attempt + 1))
  done
  expect_hash "secure-$attempt" "$hash" 0
  stop_rogues other selfsigned plain
  # 2. A real certificate with forged permissions: never matched (strict).
  # Its presence can keep a legitimate agent from joining or delivering
  # state 0 (seen in 5 of 16 runs here, Fast DDS 2.9): the run's
  # completion is reported, not asserted; if it completes, its hash must be
  # the golden one.
  start_rogue forged "$domain" --secure "$work/forged" --identity "$fid" --tick-writer
  sleep 1
  run_uavsim forged --secure "$work/sec" --domain "$domain" --join-timeout-s 15 -v
  rc=$?
  # A run in which no agent was lost must have the golden hash (anything
  # else would be an injection); agents lost at the start (their state 0
  # never arrived) or a failed join are the denial of service noted above.
  if [ "$rc" -eq 0 ] && grep -q " 0 lost" "$work/forged.out"; then
    expect_hash forged "$hash" 0
  else
    echo "NOTE: the secured run with the forged-permissions rogue present did not complete normally (uavsim exit $rc):"
    grep -E "^outcome:" "$work/forged.out" | sed 's/^/NOTE:   /'
    grep -E "join timeout|sent no state 0|declared lost" "$work/forged.err" | sed 's/^/NOTE:   /'
  fi
  stop_rogues forged
  # Control: without security the same rogue is matched and answered.
  start_rogue control "$domain2" --exit-on-assign
  sleep 1
  # In real time (about 9 s): the world's new participant needs a moment to
  # discover the rogue's VOLATILE tick reader; a fast run may be over first.
  run_uavsim plain --domain "$domain2" --realtime --speed 4
  eval "p=\$rogue_pid_control"
  kill -TERM "$p" 2>/dev/null
  wait_pid "$p" 10 || fail "control rogue did not stop"
  report=$(grep '^rogue:' "$work/rogue-control.out")
  echo "control rogue (unsecured run): $report"
  ticks=$(echo "$report" | sed -n 's/.* ticks=\([0-9]*\).*/\1/p')
  mine=$(echo "$report" | sed -n 's/.* assigns_to_me=\([0-9]*\).*/\1/p')
  sw=$(echo "$report" | sed -n 's/.* state_writer=\([0-9]*\).*/\1/p')
  [ $((${ticks:-0} + ${mine:-0})) -gt 0 ] || fail "control: the rogue got neither ticks nor an assignment"
  [ "${sw:-0}" -gt 0 ] || fail "control: the rogue's state writer matched no reader"
  echo "control: an unsecured rogue is matched (state writer $sw readers) and answered (ticks $ticks, assigned $mine)"
  # Not asserted (racy): whether its states got into the unsecured run.
  echo "control: unsecured run with the rogue: state hash $hash (golden $golden)"
  ;;

wire)
  if [ "$(id -u)" -ne 0 ] || ! command -v tcpdump >/dev/null; then
    echo "SKIP: capturing needs root and tcpdump (scripts/install-deps.sh installs it)"
    exit 77
  fi
  make_security "$work/sec"
  python3 "$src/tests/security/udp_only_profiles.py" "$src/config/dds/uavsim_profiles.xml" "$work/udp.xml" \
    >/dev/null || fail "udp-only profiles"
  capture() {  # name domain args...: one run captured into $work/<name>.pcap; sets $hash, returns its rc
    local name=$1 d=$2
    shift 2
    local p0=$((7400 + 250 * d))
    timeout 150 tcpdump -i any -U -n -w "$work/$name.pcap" "udp portrange $p0-$((p0 + 249))" \
      2>"$work/tcpdump-$name.err" &
    local tp=$!
    pids+=("$tp")
    local n=0
    until grep -q "listening on" "$work/tcpdump-$name.err" 2>/dev/null; do
      [ "$n" -ge 100 ] && { cat "$work/tcpdump-$name.err" >&2; fail "tcpdump did not start"; }
      sleep 0.1
      n=$((n + 1))
    done
    local rc
    run_uavsim "$name" --profiles "$work/udp.xml" --domain "$d" "$@"
    rc=$?
    kill -INT "$tp" 2>/dev/null
    wait_pid "$tp" 10 || kill -KILL "$tp" 2>/dev/null
    wait "$tp" 2>/dev/null
    return $rc
  }
  capture secure "$domain" --secure "$work/sec"
  expect_hash secure "$hash" $?
  capture plain "$domain2"
  expect_hash plain "$hash" $?
  python3 - "$work/secure.pcap" "$work/plain.pcap" <<'EOF' || exit 1
import struct, sys

# Field values of samples (the scenario name in assign and outcome, a key of
# the assigned scenario text) and discovery metadata (a topic and a type
# name, sent by SEDP). The permissions documents that PKI-DH exchanges in
# its handshake are signed, not encrypted (DDS-Security spec) and list the
# topic names as <topic>uavsim/state</topic>: those are not counted.
NEEDLES = [b"s2_head_on", b"waypoints_enu_m", b"uavsim/state", b"uavsim::wire::State"]

def payloads(path):
    """UDP payload bytes of every packet of a pcap file (any link type: the
    needles are searched in the whole captured frame, headers are harmless)."""
    data = open(path, "rb").read()
    magic = struct.unpack("<I", data[:4])[0]
    endian = "<" if magic in (0xA1B2C3D4, 0xA1B23C4D) else ">"
    off, frames = 24, []
    while off + 16 <= len(data):
        _, _, incl, _ = struct.unpack(endian + "IIII", data[off:off + 16])
        frames.append(data[off + 16:off + 16 + incl])
        off += 16 + incl
    return frames

secure, plain = payloads(sys.argv[1]), payloads(sys.argv[2])
def count(frames, needle):
    in_permissions = b"<topic>" + needle + b"</topic>"
    return sum(f.count(needle) - f.count(in_permissions) for f in frames)
print("captured: secured run %d packets %d bytes, unsecured run %d packets %d bytes"
      % (len(secure), sum(map(len, secure)), len(plain), sum(map(len, plain))))
ok = True
if len(secure) < 300:
    print("FAIL: the secured capture has only %d packets (a 140-step run sends far more)" % len(secure))
    ok = False
for n in NEEDLES:
    s, p = count(secure, n), count(plain, n)
    print("  %-22s unsecured %5d   secured %5d" % (n.decode(), p, s))
    if p == 0:
        print("FAIL: '%s' not in the unsecured capture: the check could not fail" % n.decode())
        ok = False
    if s != 0:
        print("FAIL: '%s' in plaintext on the wire of the secured run" % n.decode())
        ok = False
sys.exit(0 if ok else 1)
EOF
  ;;
*)
  echo "usage: $0 hash|rogue|wire BIN_DIR UAVSIM ROGUE SOURCE_DIR WORK_DIR DOMAIN DOMAIN2" >&2
  exit 2
  ;;
esac
echo "PASS: $mode"
