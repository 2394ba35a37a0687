#!/usr/bin/env bash
# Makes docs/live_view.png, the README's picture of the live page: runs
# ring_8 distributed in real time with --live, opens the page in headless
# Chromium (the live_page_chromium test's driver, with its checks) and saves
# a screenshot once the run is past step MIN_STEP, pairs closer than 25 m
# clearance highlighted.
# Usage: scripts/make-live-screenshot.sh [BUILD_DIR] [MIN_STEP]   (after a build and scripts/install-deps.sh)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${1:-$ROOT/build}"
MIN_STEP="${2:-70}"
[ -x "$BUILD/cli/uavsim" ] || { echo "make-live-screenshot: $BUILD/cli/uavsim not built" >&2; exit 2; }
# DDS domain 115 and port 28115: apart from the tests' 112..114.
NODE_PATH="$ROOT/web/node_modules" node "$ROOT/tests/web/live_page_test.cjs" "$BUILD/cli/uavsim" \
  "$ROOT/config/scenarios/ring_8.yaml" 28115 115 8 "$ROOT/docs/live_view.png" "$MIN_STEP" "?threshold=25"
echo "make-live-screenshot: wrote docs/live_view.png"
