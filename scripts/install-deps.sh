#!/usr/bin/env bash
# Installs every Debian 12 package uavsim builds, tests and runs with.
# Idempotent and non-interactive; quick when everything is present.
# Usage: scripts/install-deps.sh          (as root, or with sudo available)
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake ninja-build pkg-config git
  # core and processes
  libeigen3-dev libboost-dev libyaml-cpp-dev libspdlog-dev libfmt-dev libcli11-dev libsqlite3-dev
  # DDS
  libfastrtps-dev libfastcdr-dev fastddsgen default-jre-headless fastdds-tools libssl-dev openssl
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # fuzz tests (libFuzzer, ASan, UBSan; the main build stays on g++)
  clang-14 libclang-rt-14-dev
  # the house style (.clang-format; ctest style_clang_format)
  clang-format-14
  # integration tests: processes, namespaces; tcpdump captures the wire (DDS-Security test)
  iproute2 procps python3 tcpdump
  # uavsim report (PNG plots of a run record)
  python3-matplotlib python3-numpy
  # container files checked without an engine (docker-compose config, dockerfilelint from npm)
  docker-compose
  # the compose swarm run for real (docker_compose_swarm: engine, base images made by debootstrap)
  docker.io debootstrap
  # interoperation with another DDS implementation (Cyclone DDS, its idlc)
  cyclonedds-dev cyclonedds-tools
  # the live view's browser test and README screenshot (headless)
  chromium
)
# Debian's npm, unless an npm is already there (e.g. a nodejs package that
# bundles it and conflicts with Debian's npm).
command -v npm >/dev/null 2>&1 || PACKAGES+=(npm)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# npm packages (global), installed only if missing.
NPM_PACKAGES=(dockerfilelint)
npm_missing=()
for p in "${NPM_PACKAGES[@]}"; do
  command -v "$p" >/dev/null 2>&1 || npm_missing+=("$p")
done

# Project-local npm packages (web/package-lock.json): three.js for the live
# page, @mcap/core, ws and playwright-core for its tests. Reinstalled when the
# lock file changed.
WEB_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/web"
web_missing=0
if [ ! -f "$WEB_DIR/node_modules/.package-lock.json" ] ||
   [ "$WEB_DIR/package-lock.json" -nt "$WEB_DIR/node_modules/.package-lock.json" ]; then
  web_missing=1
fi

if [ ${#missing[@]} -eq 0 ] && [ ${#npm_missing[@]} -eq 0 ] && [ $web_missing -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
if [ ${#missing[@]} -ne 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
if [ ${#npm_missing[@]} -ne 0 ]; then
  echo "install-deps: npm install -g ${npm_missing[*]}"
  $SUDO npm install -g --no-fund --no-audit "${npm_missing[@]}"
fi
if [ $web_missing -ne 0 ]; then
  echo "install-deps: npm ci in web/ (three, @mcap/core, ws, playwright-core)"
  npm ci --prefix "$WEB_DIR" --no-fund --no-audit
fi
echo "install-deps: done"
