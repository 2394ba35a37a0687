#!/bin/sh
# The docker-compose swarm run for real (issue 14): with the image that
# docker_env.sh setup built (uavsim:latest), as a user runs it,
#   UAVSIM_SCENARIO=S UAVSIM_AGENTS=N docker-compose -f docker/compose.yaml up -d --scale agent=N
# then waits (bounded) for the world container, and checks:
# - every container (discovery server aside) exited 0: world, monitor, N agents;
# - the world's state hash equals the in-process run's (`uavsim run
#   --in-process S --seed 1` on this host) and the record's;
# - `docker-compose run --rm check` (uavsim check of the record in the volume
#   against config/checks/S.yaml; a scenario without one gets a checks file
#   holding the in-process hash) passes;
# - the record copied out of the volume holds the same decisions and
#   commands as the in-process record (`uavsim export --csv`, byte for byte).
# Containers, networks and volumes of the run's own compose project are
# removed on exit, failure included. Exit 77 (skip) with the reason if no
# engine answers or the image is missing (setup skipped).
# Usage: compose_swarm_test.sh SOURCE_DIR UAVSIM SCENARIO AGENTS OUT_DIR
set -u
src=$1 uavsim=$2 scenario=$3 agents=$4 out=$5
run_timeout_s=300
rm -rf "$out"
mkdir -p "$out"
now() { date +%s; }

if ! command -v docker >/dev/null 2>&1 || ! timeout 20 docker info >/dev/null 2>&1; then
  echo "SKIP: no container engine answers (the docker_swarm_setup test starts one as root)"
  exit 77
fi
if ! docker image inspect uavsim:latest >/dev/null 2>&1; then
  echo "SKIP: no uavsim:latest image (the docker_swarm_setup test builds it; see its output)"
  exit 77
fi

project=uavsim-test-$(echo "$scenario" | tr -c 'a-z0-9\n' '-')-$$
export UAVSIM_SCENARIO="$scenario" UAVSIM_AGENTS="$agents" UAVSIM_SEED=1 UAVSIM_RECORD=uavsim.db
compose() { timeout 180 docker-compose --ansi never -p "$project" -f "$src/docker/compose.yaml" "$@"; }
cleanup() {
  compose logs --no-color >"$out/compose.log" 2>&1
  compose --profile tools down --volumes --remove-orphans --timeout 5 >"$out/down.log" 2>&1 ||
    { echo "docker-compose down failed:"; cat "$out/down.log"; }
  left=$(docker ps -aq --filter "label=com.docker.compose.project=$project")
  [ -z "$left" ] || docker rm -f $left >/dev/null 2>&1
  docker volume ls -q --filter "label=com.docker.compose.project=$project" | xargs -r docker volume rm >/dev/null 2>&1
  docker network ls -q --filter "label=com.docker.compose.project=$project" | xargs -r docker network rm >/dev/null 2>&1
}
trap cleanup EXIT
trap 'exit 1' INT TERM
fail() {
  echo "FAIL: $*"
  exit 1
}

# The reference: the same scenario and seed in one process on this host.
"$uavsim" run --in-process "$src/config/scenarios/$scenario.yaml" --seed 1 --record "$out/in-process.db" \
  >"$out/in-process.log" 2>&1 || fail "in-process run failed: $(tail -n 5 "$out/in-process.log")"
expected=$(sed -n 's/^state hash:\{0,1\} \([0-9a-f]\{16\}\)$/\1/p' "$out/in-process.log")
[ -n "$expected" ] || fail "no state hash in the in-process run's output"
echo "in-process: state hash $expected"

t0=$(now)
compose up -d --no-build --scale agent="$agents" >"$out/up.log" 2>&1 || fail "docker-compose up: $(cat "$out/up.log")"
world=$(compose ps -q world)
[ -n "$world" ] || fail "no world container"
world_rc=$(timeout "$run_timeout_s" docker wait "$world") || fail "the world did not end within $run_timeout_s s"
t_world=$(($(now) - t0))
docker logs "$world" >"$out/world.out" 2>"$out/world.log"
cat "$out/world.out"
[ "$world_rc" = 0 ] || fail "the world exited $world_rc: $(tail -n 20 "$out/world.log")"
hash=$(sed -n 's/^outcome .*state_hash=\([0-9a-f]*\).*/\1/p' "$out/world.out")
[ "$hash" = "$expected" ] || fail "the swarm's state hash '$hash' differs from the in-process run's $expected"
echo "swarm: $agents agents, state hash $hash = in-process; compose up to world exit: $t_world s" \
  "(load $(cut -d' ' -f1-3 /proc/loadavg))"

# The agents get the shutdown tick and the monitor leaves after the outcome.
monitor=$(compose ps -q monitor)
agent_ids=$(compose ps -q agent)
n=$(echo "$agent_ids" | grep -c .)
[ "$n" -eq "$agents" ] || fail "$n agent containers, expected $agents"
for c in $monitor $agent_ids; do
  rc=$(timeout 60 docker wait "$c") || fail "container $c still running 60 s after the world"
  [ "$rc" = 0 ] || fail "container $(docker inspect --format '{{.Name}}' "$c") exited $rc"
done
echo "monitor and $n agents exited 0"

# The record, checked in a container as a user would...
checks_file=$src/config/checks/$scenario.yaml
if [ -f "$checks_file" ]; then
  compose run --rm check >"$out/check.log" 2>&1 || fail "docker-compose run --rm check: $(cat "$out/check.log")"
else
  printf 'state_hash: "%s"\nno_collision: true\n' "$expected" >"$out/checks.yaml"
  chmod 644 "$out/checks.yaml"
  compose run --rm -v "$out/checks.yaml:/checks/$scenario.yaml:ro" check uavsim check /data/uavsim.db \
    "/checks/$scenario.yaml" >"$out/check.log" 2>&1 || fail "uavsim check in the check service: $(cat "$out/check.log")"
fi
cat "$out/check.log"

# ...and copied out of the volume, compared with the in-process record.
docker cp "$monitor:/data/uavsim.db" "$out/swarm.db" || fail "docker cp of the record"
record_hash=$(python3 -c "import sqlite3, sys; print(sqlite3.connect(sys.argv[1]).execute(
  \"SELECT state_hash FROM runs WHERE source = 'distributed' AND status = 'complete'\").fetchone()[0])" "$out/swarm.db") ||
  fail "no complete distributed run in the record"
[ "$record_hash" = "$expected" ] || fail "the record's state hash $record_hash differs from $expected"
"$uavsim" export "$out/swarm.db" --csv "$out/csv-swarm" >/dev/null || fail "uavsim export of the swarm's record"
"$uavsim" export "$out/in-process.db" --csv "$out/csv-in-process" >/dev/null || fail "uavsim export (in-process)"
for table in states decisions commands; do
  rows=$(($(wc -l <"$out/csv-in-process/$table.csv") - 1))
  [ "$rows" -gt 0 ] || fail "the in-process record has no $table rows"
  if [ "$table" = states ]; then
    # compute_us is the agents' wall time: the last column, left out.
    sed 's/,[^,]*$//' "$out/csv-swarm/$table.csv" >"$out/a.csv"
    sed 's/,[^,]*$//' "$out/csv-in-process/$table.csv" >"$out/b.csv"
  else
    cp "$out/csv-swarm/$table.csv" "$out/a.csv"
    cp "$out/csv-in-process/$table.csv" "$out/b.csv"
  fi
  cmp -s "$out/a.csv" "$out/b.csv" || fail "$table differ from the in-process record: $(diff "$out/a.csv" "$out/b.csv" | head -5)"
  echo "record: $table, $rows rows, identical to the in-process record"
done
echo "ok: $scenario with $agents agents in containers; total $(($(now) - t0)) s from compose up"
