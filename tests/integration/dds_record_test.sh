#!/bin/sh
# A distributed run recorded by the monitor into an SQLite run record must
# pass the same checks as the in-process record (config/checks/): runs
# `uavsim run SCENARIO --seed 1 --domain DOMAIN --record DB` (bounded wait;
# on timeout SIGTERM to uavsim's PID, which stops its children, then
# SIGKILL), then `uavsim check DB CHECKS`. UAVSIM_TEST_VERBOSE="-v -v" in the
# environment passes -v -v to uavsim run (children's debug logs).
# Usage: dds_record_test.sh UAVSIM SCENARIO CHECKS DOMAIN DB OUT_DIR
set -u
uavsim=$1 scenario=$2 checks=$3 domain=$4 db=$5 out=$6
timeout_s=90
rm -f "$db" "$db-wal" "$db-shm"
mkdir -p "$out"
"$uavsim" run "$scenario" --seed 1 --domain "$domain" --record "$db" --out "$out" ${UAVSIM_TEST_VERBOSE:-} &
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
