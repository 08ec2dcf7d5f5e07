#!/usr/bin/env bash
# Install dependencies, build (Release; warnings are errors under CI) and run the
# whole test suite (fault injection, the stability suite and the fuzz-regression replays
# included). Tests that need ../shared skip without it, and fail under CI=true.
# The sanitizer suite and the libFuzzer runs are separate commands (docs/robustness.md):
# bash scripts/asan.sh, bash scripts/fuzz.sh SECONDS.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh
preset=release
if [ "${CI:-}" = "true" ]; then preset=ci; fi
cmake --preset "$preset" -DINKWELL_BUILD_TESTS=ON >/dev/null
cmake --build --preset "$preset" -j"$(nproc)"
ctest --preset "$preset" -j"$(nproc)" --no-tests=error
