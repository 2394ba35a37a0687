#!/bin/sh
# A monitor killed with SIGKILL mid-run leaves a valid run record holding
# every step up to its last commit: runs `uavsim run SCENARIO --realtime
# --speed 2 --record DB`, SIGKILLs the uavsim-monitor child a few seconds in,
# lets the run finish (bounded), then opens DB with Python's sqlite3 and
# asserts: integrity ok, the run is marked 'running' (never completed), some
# steps were recorded, and every recorded step 0..max holds one state per
# agent (no half-written batch).
# Usage: dds_monitor_kill_test.sh UAVSIM SCENARIO DOMAIN DB OUT_DIR AGENTS
set -u
uavsim=$1 scenario=$2 domain=$3 db=$4 out=$5 agents=$6
python=/usr/bin/python3
[ -x "$python" ] || python=python3
rm -f "$db" "$db-wal" "$db-shm"
mkdir -p "$out"
"$uavsim" run "$scenario" --seed 1 --domain "$domain" --realtime --speed 2 --record "$db" --out "$out" &
pid=$!
stop_all() {
  kill -TERM "$pid" 2>/dev/null
  sleep 5
  kill -KILL "$pid" 2>/dev/null
}
# Wait (at most 30 s) for the monitor child.
mon=""
i=0
while [ -z "$mon" ] && [ "$i" -lt 300 ]; do
  mon=$(pgrep -P "$pid" -x uavsim-monitor | head -n 1)
  sleep 0.1
  i=$((i + 1))
done
if [ -z "$mon" ]; then
  echo "no uavsim-monitor child of uavsim (pid $pid) within 30 s" >&2
  stop_all
  exit 1
fi
# Then until the monitor has recorded a step (at most 60 s: a loaded machine
# can take longer than a few seconds to join), and 2 s more: mid-run.
recorded() {
  "$python" - "$db" <<'PY' 2>/dev/null
import sqlite3, sys
con = sqlite3.connect(f"file:{sys.argv[1]}?mode=ro", uri=True)
sys.exit(0 if con.execute("SELECT count(*) FROM states").fetchone()[0] > 0 else 1)
PY
}
i=0
until recorded; do
  if [ "$i" -ge 300 ] || ! kill -0 "$pid" 2>/dev/null; then
    echo "the monitor recorded no step within 60 s (or the run ended)" >&2
    stop_all
    exit 1
  fi
  sleep 0.2
  i=$((i + 1))
done
sleep 2
kill -KILL "$mon"
echo "killed uavsim-monitor (pid $mon)"
# The run goes on without the monitor; bound the wait at 90 s.
i=0
while kill -0 "$pid" 2>/dev/null; do
  if [ "$i" -ge 900 ]; then
    echo "uavsim run still running 90 s after the monitor was killed" >&2
    stop_all
    exit 1
  fi
  sleep 0.1
  i=$((i + 1))
done
wait "$pid"
echo "uavsim run exited $? (a failed monitor is reported)"
"$python" - "$db" "$agents" <<'PY'
import sqlite3, sys
db, agents = sys.argv[1], int(sys.argv[2])
con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
ok = con.execute("PRAGMA integrity_check").fetchone()[0]
assert ok == "ok", f"integrity_check: {ok}"
runs = con.execute("SELECT run_id, status FROM runs").fetchall()
assert len(runs) == 1, f"expected one run, got {runs}"
run_id, status = runs[0]
assert status == "running", f"the killed monitor's run is marked {status!r}, expected 'running'"
rows = con.execute("SELECT step, COUNT(*) FROM states WHERE run_id = ? GROUP BY step ORDER BY step", (run_id,)).fetchall()
assert rows, "no step recorded before the kill"
steps = [s for s, _ in rows]
assert steps == list(range(len(steps))), f"recorded steps are not 0..{len(steps) - 1}: {steps[:5]}..."
bad = [(s, c) for s, c in rows if c != agents]
assert not bad, f"steps without one state per agent: {bad[:5]}"
print(f"record valid: {len(steps)} steps of {agents} agents committed before the kill, run status {status}")
PY
