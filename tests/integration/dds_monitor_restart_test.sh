#!/bin/sh
# A monitor killed with SIGKILL mid-run and restarted continues the run:
# world, monitor and agents are started by hand (world in real time at
# --speed 4, so the run lasts about 9 s), the monitor is SIGKILLed about 3 s
# in and a new one started on the same record half a second later. The
# agents' state writers keep 256 steps and the world's event writer its last
# 1000 events, so the new monitor can fill in what its predecessor had not
# committed. Then:
#   MODE=db:   `uavsim check RECORD CHECKS` passes in full (state hash equal
#              to the golden one: every step recorded exactly, no gap; the
#              run completed) and the record holds one run;
#   MODE=file: the monitor records into --out DIR (DIR/record.db) and the
#              run's files come from `uavsim export --run-files`:
#              summary.json has the golden hash and lists the gap(s), if
#              any; every step of the reference run is either in
#              separations.csv, with the reference's values, or inside a
#              listed gap, never both, and the gaps are within the run.
# Every wait is bounded; every process is killed by PID on exit.
# Usage: dds_monitor_restart_test.sh MODE BIN_DIR UAVSIM SCENARIO CHECKS DOMAIN WORKDIR
set -u
mode=$1 bin=$2 uavsim=$3 scenario=$4 checks=$5 domain=$6 work=$7
rm -rf "$work"
mkdir -p "$work"
pids=""
cleanup() {
  for p in $pids; do kill -KILL "$p" 2>/dev/null; done
  # What this test's processes left in /dev/shm (they are all dead now).
  for p in $pids; do rm -f /dev/shm/*_"$p" /dev/shm/*_"$p"_* 2>/dev/null; done
}
trap cleanup EXIT
if [ "$mode" = db ]; then
  sink="--record $work/run.db"
else
  sink="--out $work/out"
fi
start_monitor() {  # extra options
  # shellcheck disable=SC2086
  "$bin/uavsim-monitor" --domain "$domain" $sink --log-level info "$@" 2>>"$work/monitor.log" &
  monitor=$!
  pids="$pids $monitor"
}
start_monitor
agents=$(grep -c '^  - name:' "$scenario")
i=0
while [ "$i" -lt "$agents" ]; do
  "$bin/uavsim-agent" --domain "$domain" --log-level warn 2>>"$work/agents.log" &
  pids="$pids $!"
  i=$((i + 1))
done
"$bin/uavsim-world" "$scenario" --domain "$domain" --seed 1 --agents "$agents" --monitors 1 --mode realtime \
  --speed 4 --join-timeout-s 30 --log-level info >"$work/world.out" 2>"$work/world.log" &
world=$!
pids="$pids $world"
# Wait (at most 40 s) for the run to start, then 3 s into it.
i=0
until grep -q "slot" "$work/world.log" 2>/dev/null; do
  i=$((i + 1))
  if [ "$i" -gt 400 ]; then echo "the run did not start within 40 s" >&2; cat "$work/world.log" >&2; exit 1; fi
  sleep 0.1
done
sleep 3
kill -KILL "$monitor"
echo "killed uavsim-monitor (pid $monitor)"
sleep 0.5
# The new monitor discovers by unicast over UDP (--peers 127.0.0.1), not
# over shared memory: Fast DDS 2.9 gives a process started after a SIGKILL
# the dead one's ports, and the processes that knew the dead one keep its
# shared-memory port cached, so what they send there never reaches the new
# one (seen 1 in 5 beside other tests: the restarted monitor never heard of
# the world). docs/RELIABILITY.md says so for users.
start_monitor --peers 127.0.0.1
echo "restarted uavsim-monitor (pid $monitor)"
i=0
while kill -0 "$world" 2>/dev/null; do
  i=$((i + 1))
  if [ "$i" -gt 600 ]; then echo "the world is still running after 60 s" >&2; exit 1; fi
  sleep 0.1
done
wait "$world"
rc=$?
[ "$rc" -eq 0 ] || { echo "world exited $rc" >&2; cat "$work/world.log" >&2; exit 1; }
# The restarted monitor leaves on the world's shutdown command (bounded).
i=0
while kill -0 "$monitor" 2>/dev/null; do
  i=$((i + 1))
  if [ "$i" -gt 150 ]; then
    echo "the restarted monitor still runs 15 s after the world; its log:" >&2
    tail -n 30 "$work/monitor.log" >&2
    exit 1
  fi
  sleep 0.1
done
wait "$monitor"
rc=$?
[ "$rc" -eq 0 ] || { echo "restarted monitor exited $rc" >&2; cat "$work/monitor.log" >&2; exit 1; }
grep -q "continuing" "$work/monitor.log" || { echo "the new monitor did not continue the run:" >&2; cat "$work/monitor.log" >&2; exit 1; }
golden=$(sed -n 's/^ *state_hash: *"\{0,1\}\([0-9a-f]\{16\}\)"\{0,1\}.*/\1/p' "$checks" | head -n 1)
if [ "$mode" = db ]; then
  "$uavsim" check "$work/run.db" "$checks" || { cat "$work/monitor.log" >&2; exit 1; }
  runs=$(python3 -c 'import sqlite3, sys; print(sqlite3.connect(sys.argv[1]).execute("SELECT count(*) FROM runs").fetchone()[0])' "$work/run.db")
  [ "$runs" -eq 1 ] || { echo "expected 1 run in the record, got $runs" >&2; exit 1; }
else
  "$uavsim" export "$work/out/record.db" --run-files "$work/files" >/dev/null || exit 1
  summary=$(ls "$work"/files/run-*/summary.json)
  grep -q "\"state_hash\": \"$golden\"" "$summary" || { echo "summary hash is not $golden" >&2; cat "$summary" >&2; exit 1; }
  "$uavsim" run --in-process "$scenario" --seed 1 --record "$work/ref.db" >/dev/null || exit 1
  python3 - "$summary" "$(dirname "$summary")/separations.csv" "$work/ref.db" <<'PY' || exit 1
import csv, json, sqlite3, sys
summary = json.load(open(sys.argv[1]))
gaps = summary["separation_gaps"]
ref = {}
for step, a, b, d in sqlite3.connect(sys.argv[3]).execute(
        "SELECT step, agent_a, agent_b, distance_m FROM separations"):
    ref[(step, a, b)] = d
got = {}
for row in csv.DictReader(open(sys.argv[2])):
    key = (int(row["step"]), int(row["agent_a"]), int(row["agent_b"]))
    assert key not in got, f"step {key} recorded twice"
    got[key] = float(row["distance_m"])
in_gap = lambda step: any(lo <= step <= hi for lo, hi in gaps)
last = max(k[0] for k in ref)
assert all(0 <= lo <= hi <= last for lo, hi in gaps), f"gaps {gaps} outside 0..{last}"
for key, d in ref.items():
    if in_gap(key[0]):
        assert key not in got, f"{key} is recorded and inside a gap {gaps}"
    else:
        assert key in got, f"{key} is neither recorded nor in a gap {gaps}"
        assert got[key] == d, f"{key}: recorded {got[key]!r}, reference {d!r}"
assert set(got) <= set(ref), "rows that the reference run does not have"
print(f"separations: {len(got)} rows equal to the reference, gaps {gaps}")
PY
fi
echo "monitor restarted mid-run: the record is complete and exact"
