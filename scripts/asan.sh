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
# Keep going past a target that does not build, so the rest of the suite still
# runs and says what it found; the build failure still fails the script.
keep_going=-k
grep -q '^CMAKE_GENERATOR:INTERNAL=Ninja' "build/$preset/CMakeCache.txt" && keep_going="-k0"
build_rc=0
cmake --build --preset "$preset" -j"$jobs" -- "$keep_going" || build_rc=$?
built=$(date +%s)
echo "asan: build took $((built - start)) s; exit $build_rc"

rc=0
ctest --preset "$preset" -j"$jobs" --no-tests=error "$@" || rc=$?
done_at=$(date +%s)
log=build/$preset/Testing/Temporary/LastTest.log
echo "asan: tests took $((done_at - built)) s; ctest exit $rc"
((build_rc == 0)) || { echo "asan: the build failed (exit $build_rc): targets above did not build"; rc=1; }
selection="the whole suite"
(($#)) && selection="ctest $*"
if [[ -f $log ]]; then
  # ctest above already listed every test with its result and the time per label.
  echo "asan: ran $selection: $(grep -c '^[0-9]*/[0-9]* Testing: ' "$log") tests (list: $log)"
fi
exit "$rc"
