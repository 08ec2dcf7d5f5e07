#!/usr/bin/env bash
# scripts/asan.sh [CTEST_ARGS...]: build the asan preset (clang, ASan + UBSan,
# libFuzzer targets) and run the test suite under it: the whole suite by
# default, or the slice CTEST_ARGS select (e.g. -L fuzz, -LE golden).
# Prints the build and test wall times and the list of tests that ran; the
# suppressions for third-party libraries are cmake/lsan.supp and
# cmake/ubsan.supp (set by the asan test preset).
set -euo pipefail
cd "$(dirname "$0")/.."
preset=asan
jobs=${JOBS:-$(nproc)}

start=$(date +%s)
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j"$jobs"
built=$(date +%s)
echo "asan: build took $((built - start)) s"

rc=0
ctest --preset "$preset" -j"$jobs" --no-tests=error "$@" || rc=$?
done_at=$(date +%s)
log=build/$preset/Testing/Temporary/LastTest.log
echo "asan: tests took $((done_at - built)) s; ctest exit $rc"
selection="the whole suite"
(($#)) && selection="ctest $*"
if [[ -f $log ]]; then
  # ctest above already listed every test with its result and the time per label.
  echo "asan: ran $selection: $(grep -c '^[0-9]*/[0-9]* Testing: ' "$log") tests (list: $log)"
fi
exit "$rc"
