#!/bin/sh
# The container engine and the uavsim image for the compose swarm tests
# (ctest fixture docker_swarm), as the README tells a user to do it:
#
#   docker_env.sh setup SOURCE_DIR STATE_DIR
#     1. engine: use the one that answers `docker info`; else, as root, start
#        `dockerd --iptables=false --bridge=none` in the background (log and
#        pid in STATE_DIR) and wait for it, at most 60 s;
#     2. base images: if `debian:12` is missing, make it from Debian's own
#        packages (no registry is reachable): `debootstrap --variant=minbase
#        bookworm DIR MIRROR` with MIRROR from the machine's apt sources,
#        `tar -C DIR -c . | docker import - debian:12`; tag `debian:12-slim`;
#     3. `docker build --network host -f docker/Dockerfile -t uavsim:latest
#        SOURCE_DIR` (once per ctest run: both swarm tests use the image).
#     Prints how long each part took. Exit 77 (skip) with the reason when no
#     engine can be had (not root, no dockerd, the daemon does not start),
#     1 on any other failure.
#   docker_env.sh teardown STATE_DIR
#     Stops the daemon setup started (by its pid; SIGTERM, then SIGKILL after
#     30 s), if it did. Removes nothing else: the images stay as a cache.
set -u
cmd=${1:-}

now() { date +%s; }

engine_up() { timeout 20 docker info >/dev/null 2>&1; }

# The first Debian mirror of the apt sources (deb822 or one-line format).
mirror() {
  local_m=
  if [ -r /etc/apt/sources.list.d/debian.sources ]; then
    local_m=$(sed -n 's/^URIs:[[:space:]]*\([^[:space:]]*\).*/\1/p' /etc/apt/sources.list.d/debian.sources |
      grep -v -- '-security' | head -n 1)
  fi
  if [ -z "$local_m" ] && [ -r /etc/apt/sources.list ]; then
    local_m=$(sed -n 's/^deb[[:space:]]\+\(\[[^]]*\][[:space:]]\+\)\?\([^[:space:]]*\)[[:space:]].*/\2/p' \
      /etc/apt/sources.list | grep -v -- '-security' | head -n 1)
  fi
  echo "${local_m:-http://deb.debian.org/debian}"
}

stop_pid() {  # PID SECONDS
  kill -TERM "$1" 2>/dev/null || return 0
  i=0
  while kill -0 "$1" 2>/dev/null && [ $i -lt $(($2 * 10)) ]; do sleep 0.1; i=$((i + 1)); done
  if kill -0 "$1" 2>/dev/null; then
    echo "docker_env: dockerd (pid $1) still running after $2 s: SIGKILL"
    kill -KILL "$1" 2>/dev/null
  fi
}

case "$cmd" in
setup)
  src=$2 state=$3
  mkdir -p "$state"
  rm -f "$state/dockerd.pid"
  if ! command -v docker >/dev/null 2>&1; then
    echo "SKIP: no docker client (scripts/install-deps.sh installs docker.io)"
    exit 77
  fi
  t0=$(now)
  if engine_up; then
    echo "docker_env: using the running engine"
  else
    if [ "$(id -u)" -ne 0 ]; then
      echo "SKIP: no container engine runs and starting dockerd needs root"
      exit 77
    fi
    if ! command -v dockerd >/dev/null 2>&1; then
      echo "SKIP: no container engine runs and there is no dockerd (Debian's docker.io)"
      exit 77
    fi
    # Its own session: the daemon outlives this script (ctest waits for a
    # test's process group), and holds none of its output pipes.
    setsid dockerd --iptables=false --bridge=none </dev/null >"$state/dockerd.log" 2>&1 &
    pid=$!
    echo "$pid" >"$state/dockerd.pid"
    i=0
    until engine_up; do
      if ! kill -0 "$pid" 2>/dev/null || [ $i -ge 60 ]; then
        echo "SKIP: dockerd --iptables=false --bridge=none did not come up within 60 s (pid $pid):"
        tail -n 20 "$state/dockerd.log"
        stop_pid "$pid" 10
        rm -f "$state/dockerd.pid"
        exit 77
      fi
      sleep 1
      i=$((i + 1))
    done
    echo "docker_env: started dockerd (pid $pid) in $(($(now) - t0)) s;" \
      "storage driver $(docker info --format '{{.Driver}}' 2>/dev/null)"
  fi

  t1=$(now)
  if docker image inspect debian:12 >/dev/null 2>&1; then
    echo "docker_env: base image debian:12 present"
  else
    if ! command -v debootstrap >/dev/null 2>&1 || [ "$(id -u)" -ne 0 ]; then
      echo "SKIP: no debian:12 image, and making one needs root and debootstrap (no registry is reachable)"
      exit 77
    fi
    m=$(mirror)
    root=$state/rootfs
    rm -rf "$root"
    echo "docker_env: debootstrap --variant=minbase bookworm $root $m"
    if ! debootstrap --variant=minbase bookworm "$root" "$m" >"$state/debootstrap.log" 2>&1; then
      echo "debootstrap failed:"
      tail -n 20 "$state/debootstrap.log"
      rm -rf "$root"
      exit 1
    fi
    if ! tar -C "$root" -c . | docker import - debian:12 >/dev/null; then
      echo "docker import failed"
      rm -rf "$root"
      exit 1
    fi
    rm -rf "$root"
    echo "docker_env: base image debian:12 made in $(($(now) - t1)) s"
  fi
  docker tag debian:12 debian:12-slim || exit 1

  t2=$(now)
  if ! docker build --network host -f "$src/docker/Dockerfile" -t uavsim:latest "$src" >"$state/build.log" 2>&1; then
    echo "docker build failed:"
    tail -n 40 "$state/build.log"
    exit 1
  fi
  echo "docker_env: docker build --network host -t uavsim:latest: $(($(now) - t2)) s" \
    "(image $(docker image inspect --format '{{.Size}}' uavsim:latest) bytes; load $(cut -d' ' -f1-3 /proc/loadavg))"
  echo "docker_env: setup took $(($(now) - t0)) s"
  ;;
teardown)
  state=$2
  if [ -s "$state/dockerd.pid" ]; then
    pid=$(cat "$state/dockerd.pid")
    echo "docker_env: stopping dockerd (pid $pid)"
    stop_pid "$pid" 30
    rm -f "$state/dockerd.pid"
  else
    echo "docker_env: no dockerd started by setup"
  fi
  ;;
*)
  echo "usage: docker_env.sh setup SOURCE_DIR STATE_DIR | teardown STATE_DIR" >&2
  exit 2
  ;;
esac
