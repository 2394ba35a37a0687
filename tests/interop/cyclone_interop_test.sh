#!/bin/sh
# Interoperation with an independent DDS implementation: a Cyclone DDS
# participant (cyclone_state_reader, types from Cyclone's idlc) joins the
# domain of a distributed run (Fast DDS uavsim-world, one uavsim-agent per
# agent, uavsim-monitor recording to SQLite; seed 1; the default profile, so
# Fast DDS uses shared memory between its own processes and UDP to Cyclone),
# reads every uavsim/state and the uavsim/outcome, and compare_record.py
# checks each sample against the monitor's record field by field, bit for
# bit, and the run's hash against the in-process run's. The Cyclone
# participant publishes nothing, so the world does not count it.
# Every wait is bounded; every process is stopped by PID.
# Usage: cyclone_interop_test.sh BIN_DIR UAVSIM READER COMPARE_PY SCENARIO DOMAIN OUT_DIR
#   (BIN_DIR: uavsim-world, uavsim-agent, uavsim-monitor)
set -u
bin=$1 uavsim=$2 reader=$3 compare=$4 scenario=$5 domain=$6 out=$7
run_timeout_s=90
rm -rf "$out"
mkdir -p "$out"
db=$out/distributed.db ref=$out/in-process.db samples=$out/cyclone_samples.txt
reader_pid= pids= world_pid=

stop() {  # PID: SIGTERM, 5 s, SIGKILL
  [ -n "$1" ] || return 0
  kill -TERM "$1" 2>/dev/null || return 0
  i=0
  while kill -0 "$1" 2>/dev/null && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
  kill -KILL "$1" 2>/dev/null
  wait "$1" 2>/dev/null
}
cleanup() {
  for pid in $world_pid $pids; do stop "$pid"; done
  stop "$reader_pid"
}
trap cleanup EXIT
trap 'exit 1' INT TERM

# wait_for PID SECONDS: waits for PID to exit, at most SECONDS; its exit code
# is in $waited_rc (124 if it was still running).
wait_for() {
  i=0
  while kill -0 "$1" 2>/dev/null; do
    if [ $i -ge $(($2 * 10)) ]; then
      waited_rc=124
      return
    fi
    sleep 0.1
    i=$((i + 1))
  done
  wait "$1"
  waited_rc=$?
}

"$reader" "$domain" "$samples" $((run_timeout_s + 30)) >"$out/reader.log" 2>&1 &
reader_pid=$!
i=0
until grep -q '^ready' "$out/reader.log" 2>/dev/null; do
  if ! kill -0 "$reader_pid" 2>/dev/null || [ $i -ge 100 ]; then
    echo "the Cyclone reader did not get ready within 10 s:" >&2
    cat "$out/reader.log" >&2
    exit 1
  fi
  sleep 0.1
  i=$((i + 1))
done

# The Cyclone participant must have matched every agent's state writer and
# the world's outcome writer before the run starts: a fast run is over in
# well under a second, sooner than a discovery may take. The world waits for
# its agents and its monitor, so it and the agents start first, and the
# monitor (the last participant the world waits for) once the reader
# reports those writers matched.
agents=$("$uavsim" validate "$scenario" | sed -n 's/.*: ok (.*, \([0-9][0-9]*\) agents)$/\1/p')
if [ -z "$agents" ]; then
  echo "cannot tell the agent count of $scenario" >&2
  exit 1
fi
"$bin/uavsim-world" "$scenario" --domain "$domain" --seed 1 --agents "$agents" --monitors 1 \
  --join-timeout-s 40 >"$out/world.out" 2>"$out/world.log" &
world_pid=$!
i=0
while [ $i -lt "$agents" ]; do
  "$bin/uavsim-agent" --domain "$domain" >"$out/agent$i.log" 2>&1 &
  pids="$pids $!"
  i=$((i + 1))
done
matched_writers() {  # TOPIC TYPE
  grep -c "^matched writer: topic $1 type $2 RELIABLE TRANSIENT_LOCAL partitions 0 " "$out/reader.log"
}
i=0
until [ "$(matched_writers uavsim/state uavsim::wire::State)" -ge "$agents" ] &&
  [ "$(matched_writers uavsim/outcome uavsim::wire::Outcome)" -ge 1 ]; do
  if [ $i -ge 200 ] || ! kill -0 "$world_pid" 2>/dev/null; then
    echo "the Cyclone reader did not match the $agents agents' state writers and the world's outcome writer" \
      "within 20 s (or the world ended):" >&2
    cat "$out/reader.log" >&2
    exit 1
  fi
  sleep 0.1
  i=$((i + 1))
done
"$bin/uavsim-monitor" --domain "$domain" --record "$db" --out "$out/monitor" >"$out/monitor.log" 2>&1 &
pids="$pids $!"
wait_for "$world_pid" "$run_timeout_s"
[ "$waited_rc" -eq 124 ] || world_pid=
cat "$out/world.out"
if [ "$waited_rc" -ne 0 ]; then
  echo "uavsim-world exited $waited_rc (124: still running after ${run_timeout_s} s):" >&2
  tail -n 20 "$out/world.log" >&2
  exit 1
fi
# The agents get the shutdown tick and the monitor leaves after the
# outcome: every one of them within 15 s.
for pid in $pids; do
  wait_for "$pid" 15
  if [ "$waited_rc" -ne 0 ]; then
    echo "process $pid ended with $waited_rc (124: still running 15 s after the world)" >&2
    exit 1
  fi
done
pids=

# The reader ends 2 s after the last state once it has the outcome.
wait_for "$reader_pid" 30
reader_pid_done=$reader_pid
reader_pid=
cat "$out/reader.log"
if [ "$waited_rc" -ne 0 ]; then
  echo "the Cyclone reader (pid $reader_pid_done) ended with $waited_rc (124: still running after 30 s)" >&2
  [ "$waited_rc" -eq 124 ] && reader_pid=$reader_pid_done
  exit 1
fi
# No more state writers than agents: the Cyclone participant saw the run's
# writers only (it publishes nothing; the world counted agents and monitor).
n=$(matched_writers uavsim/state uavsim::wire::State)
if [ "$n" -ne "$agents" ]; then
  echo "the Cyclone reader matched $n uavsim/state writers, the run has $agents agents" >&2
  exit 1
fi

"$uavsim" run --in-process "$scenario" --seed 1 --record "$ref" >"$out/in-process.log" 2>&1 || {
  echo "in-process run failed:" >&2
  cat "$out/in-process.log" >&2
  exit 1
}
python3 "$compare" "$samples" "$db" "$ref"
