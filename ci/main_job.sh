#!/usr/bin/env bash
# The README's main-job command: set-up, release build, then `polystance run` on the embedded
# default scenario; the outputs go to out/run/ (or to the directory given as $1).
source "$(dirname "$0")/common.sh"
bash ci/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$JOBS" --target polystance
build/release/apps/polystance run --output "${1:-out/run}"
