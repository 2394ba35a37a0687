#!/bin/sh
# Distributed Monte Carlo (long-lived processes serving run after run) gives
# the in-process study's results: the same table except the measured
# compute times, and the same state hash for every seed, both read from
# their run records. Bounded: each uavsim call runs under `timeout`, which
# sends SIGTERM (uavsim then stops its children) and SIGKILL 10 s later.
# Usage: montecarlo_distributed_test.sh UAVSIM SCENARIO DOMAIN WORKDIR
set -u
uavsim=$1 scenario=$2 domain=$3 work=$4
runs=4
rm -rf "$work"
mkdir -p "$work"
cd "$work" || exit 1
timeout -k 10 120 "$uavsim" montecarlo "$scenario" --runs "$runs" --seed 11 --modes interval,off \
  --domain "$domain" --record distributed.db --markdown distributed.md >distributed.out 2>distributed.err
rc=$?
if [ "$rc" -ne 0 ]; then
  echo "distributed montecarlo exited $rc" >&2
  cat distributed.err >&2
  exit 1
fi
timeout -k 10 120 "$uavsim" montecarlo "$scenario" --runs "$runs" --seed 11 --modes interval,off \
  --in-process --record in-process.db --markdown in-process.md >in-process.out 2>in-process.err || {
  echo "in-process montecarlo failed" >&2
  cat in-process.err >&2
  exit 1
}
# The table rows without the last column (compute times are measured).
strip() { grep '^| ' "$1" | grep -v -e '^| scenario ' -e '^|---' | sed 's/| [^|]*|$//'; }
strip distributed.md >distributed.rows
strip in-process.md >in-process.rows
if [ "$(wc -l <in-process.rows)" -ne 2 ]; then
  echo "expected 2 table rows (2 modes), got:" >&2
  cat in-process.md >&2
  exit 1
fi
if ! cmp -s distributed.rows in-process.rows; then
  echo "the distributed table differs from the in-process one:" >&2
  diff distributed.rows in-process.rows >&2
  exit 1
fi
# seed and state hash of every run, from the records (python3's sqlite3).
hashes() {
  python3 -c 'import sqlite3, sys
for seed, h in sqlite3.connect(sys.argv[1]).execute("SELECT seed, state_hash FROM runs ORDER BY seed, state_hash"):
    print(seed, h)' "$1"
}
hashes distributed.db >d.hashes || exit 1
hashes in-process.db >i.hashes || exit 1
if [ "$(wc -l <d.hashes)" -ne $((2 * runs)) ]; then
  echo "expected $((2 * runs)) runs in distributed.db, got $(wc -l <d.hashes)" >&2
  exit 1
fi
if ! cmp -s d.hashes i.hashes; then
  echo "state hashes differ (seed hash):" >&2
  diff d.hashes i.hashes >&2
  exit 1
fi
echo "distributed Monte Carlo: $(wc -l <d.hashes) runs, table and hashes equal to in-process"
