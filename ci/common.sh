# Sourced by the ci/ scripts: repository root, job count, pinned property-test seed.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
JOBS="${JOBS:-$(nproc)}"
# rapidcheck: a pinned seed in CI (printed by rapidcheck on failure); override for long runs, e.g.
# RC_PARAMS="seed=7 max_success=2000".
export RC_PARAMS="${RC_PARAMS:-seed=20261214 max_success=200}"
step() { printf '\n=== %s ===\n' "$*"; }

# configure_build_test PRESET: configure, build and run ctest for one preset.
configure_build_test() {
  local preset="$1"
  step "configure ($preset)"
  cmake --preset "$preset" >/dev/null
  step "build ($preset)"
  cmake --build --preset "$preset" -j "$JOBS"
  step "ctest ($preset)"
  ctest --preset "$preset" -j "$JOBS"
}
