#!/usr/bin/env bash
# The README's test command: set-up, then every CI configuration (spec/ci.md CI-002).
source "$(dirname "$0")/common.sh"
bash ci/setup.sh
step "traceability"
python3 ci/check_traceability
bash ci/release.sh
bash ci/asan_ubsan.sh
bash ci/fuzz_smoke.sh
step "all checks passed"
