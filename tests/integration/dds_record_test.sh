#!/bin/sh
# A distributed run recorded by the monitor into an SQLite run record must
# pass the same checks as the in-process record (config/checks/), and hold
# the same decisions and commands as the in-process record of the same run
# (compared as `uavsim export --csv` output, byte for byte): runs
# `uavsim run SCENARIO --seed 1 --domain DOMAIN --record DB` (bounded wait;
# on timeout SIGTERM to uavsim's PID, which stops its children, then
# SIGKILL), then `uavsim check DB CHECKS`. UAVSIM_TEST_VERBOSE="-v -v" in the
# environment passes -v -v to uavsim run (children's debug logs).
# Usage: dds_record_test.sh UAVSIM SCENARIO CHECKS DOMAIN DB OUT_DIR [FEED]
#   FEED: the monitor's --state-feed (default: uavsim run's, world)
set -u
uavsim=$1 scenario=$2 checks=$3 domain=$4 db=$5 out=$6 feed=${7:-world}
timeout_s=90
rm -f "$db" "$db-wal" "$db-shm"
mkdir -p "$out"
"$uavsim" run "$scenario" --seed 1 --domain "$domain" --record "$db" --out "$out" --state-feed "$feed" \
  ${UAVSIM_TEST_VERBOSE:-} &
pid=$!
waited=0
while kill -0 "$pid" 2>/dev/null; do
  if [ "$waited" -ge $((timeout_s * 10)) ]; then
    echo "uavsim run (pid $pid) still running after ${timeout_s} s: stopping it" >&2
    kill -TERM "$pid" 2>/dev/null
    sleep 5
    kill -KILL "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
    exit 1
  fi
  sleep 0.1
  waited=$((waited + 1))
done
wait "$pid"
rc=$?
if [ "$rc" -ne 0 ]; then
  echo "uavsim run exited $rc" >&2
  exit 1
fi
"$uavsim" check "$db" "$checks"
rc=$?
if [ "$rc" -ne 0 ]; then
  echo "uavsim check exited $rc" >&2
  exit 1
fi
# The agents' decisions travel with their states: the distributed record must
# explain every manoeuvre exactly as the in-process one does.
ref="$db.in-process.db"
rm -f "$ref" "$ref-wal" "$ref-shm"
rm -rf "$out/csv-distributed" "$out/csv-in-process"
"$uavsim" run --in-process "$scenario" --seed 1 --record "$ref" >/dev/null || { echo "in-process run failed" >&2; exit 1; }
"$uavsim" export "$db" --csv "$out/csv-distributed" >/dev/null || exit 1
"$uavsim" export "$ref" --csv "$out/csv-in-process" >/dev/null || exit 1
for table in decisions commands; do
  rows=$(($(wc -l <"$out/csv-in-process/$table.csv") - 1))
  if [ "$rows" -le 0 ]; then
    echo "the in-process record has no $table rows" >&2
    exit 1
  fi
  if ! cmp -s "$out/csv-distributed/$table.csv" "$out/csv-in-process/$table.csv"; then
    echo "$table differ between the distributed and the in-process record:" >&2
    diff "$out/csv-distributed/$table.csv" "$out/csv-in-process/$table.csv" | head -5 >&2
    exit 1
  fi
  echo "$table: $rows rows, identical to the in-process record"
done
