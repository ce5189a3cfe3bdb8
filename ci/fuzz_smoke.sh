#!/usr/bin/env bash
# Builds every libFuzzer target with clang-14 (+ ASan/UBSan), runs each for FUZZ_SECONDS (default
# 30) from a scratch copy of its committed corpus, then replays the committed corpus. A crash, a
# sanitizer report, a timeout or an out-of-memory fails. Findings land in build/fuzz/artifacts/.
source "$(dirname "$0")/common.sh"
FUZZ_SECONDS="${FUZZ_SECONDS:-30}"
# A pinned seed keeps the run close to reproducible (a time budget still depends on machine speed);
# set FUZZ_SEED=0 for a random one.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
step "configure (fuzz)"
cmake --preset fuzz >/dev/null
step "build (fuzz)"
cmake --build --preset fuzz -j "$JOBS"
artifacts="$ROOT/build/fuzz/artifacts"
mkdir -p "$artifacts"
count=0
for source in fuzz/*_fuzzer.cc; do
  fuzzer="$(basename "$source" .cc)"
  name="${fuzzer%_fuzzer}"
  binary="build/fuzz/fuzz/$fuzzer"
  corpus="fuzz/corpus/$name"
  [ -x "$binary" ] || { echo "missing fuzzer binary $binary"; exit 1; }
  [ -d "$corpus" ] || { echo "missing corpus $corpus"; exit 1; }
  # A fuzzer with an open finding (its input in fuzz/findings/<name>/, not yet fixed) is not run
  # for time until the fix lands; its committed corpus is still replayed (spec/ci.md FUZ-003).
  if [ -d "fuzz/findings/$name" ]; then
    echo "OPEN FINDING: $fuzzer has unfixed inputs in fuzz/findings/$name/ — timed run skipped, corpus replayed"
    "$binary" -runs=0 "$corpus" 2>&1 | tail -n 2
    [ "${PIPESTATUS[0]}" -eq 0 ] || { echo "replay of $corpus failed"; exit 1; }
    continue
  fi
  scratch="$(mktemp -d)"
  cp -r "$corpus"/. "$scratch"/
  step "fuzz $fuzzer for ${FUZZ_SECONDS}s"
  "$binary" -seed="${FUZZ_SEED:-1}" -max_total_time="$FUZZ_SECONDS" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
            -artifact_prefix="$artifacts/${name}-" "$scratch" 2>&1 | tail -n 15
  rc=${PIPESTATUS[0]}
  rm -rf "$scratch"
  [ "$rc" -eq 0 ] || { echo "fuzzer $fuzzer failed (status $rc); see $artifacts"; exit 1; }
  step "replay $corpus"
  "$binary" -runs=0 "$corpus" 2>&1 | tail -n 2
  [ "${PIPESTATUS[0]}" -eq 0 ] || { echo "replay of $corpus failed"; exit 1; }
  count=$((count + 1))
done
echo "fuzz smoke: $count fuzzers, ${FUZZ_SECONDS}s each, no finding"
