#!/usr/bin/env bash
# Runs one libFuzzer target for a bounded time: FUZZER SEED_CORPUS WORK_DIR SECONDS.
# New inputs go to WORK_DIR/corpus (the seed corpus in tests/ is only read);
# a crash leaves its input in WORK_DIR/artifacts and fails the test.
set -euo pipefail
fuzzer=$1 seeds=$2 work=$3 seconds=$4
if [ ! -x "$fuzzer" ]; then
  echo "run_fuzzer: $fuzzer not built" >&2
  exit 1
fi
mkdir -p "$work/corpus" "$work/artifacts"
rm -f "$work"/artifacts/*
set +e
# -timeout: one input taking over 10 s is a hang; -rss_limit_mb bounds memory
# (an oversized allocation is a crash); -max_len as large as a scenario file
# worth fuzzing.
ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0 \
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  "$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
    -print_final_stats=1 -artifact_prefix="$work/artifacts/" "$work/corpus" "$seeds" 2>"$work/log"
rc=$?
set -e
grep -E "^(stat::number_of_executed_units|stat::peak_rss_mb|stat::new_units_added)|^#[0-9]+.*(DONE|INITED)" "$work/log" || true
if [ $rc -ne 0 ]; then
  tail -n 60 "$work/log"
  echo "run_fuzzer: $(basename "$fuzzer") failed (exit $rc); inputs in $work/artifacts:" >&2
  ls -l "$work/artifacts" >&2
  exit 1
fi
echo "run_fuzzer: $(basename "$fuzzer") ran ${seconds} s without a crash"
