#!/usr/bin/env bash
# Release build + the whole ctest suite (unit, property, fuzz_replay, ...).
source "$(dirname "$0")/common.sh"
configure_build_test release
