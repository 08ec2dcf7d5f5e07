#!/usr/bin/env bash
# scripts/fuzz.sh SECONDS [TARGET...]: run each libFuzzer target for SECONDS.
#
# Builds the fuzz targets in the asan preset's build (clang, ASan + UBSan +
# libFuzzer; configured if needed), gathers the seed corpora from ../shared/data
# (tests/fuzz/gather_seeds.sh), then runs each target (default: all) for SECONDS
# (as many at once as JOBS, default nproc) and prints one line per target:
#   fuzz <target>: <N> executions in <S> s, <K> crashes
# Crash, leak, timeout and oom inputs are saved under
# build/asan/fuzz-artifacts/<target>/; inputs that found new coverage under
# build/asan/fuzz-corpus/<target>/ (kept between runs). libFuzzer stops at the
# first crash; the target is restarted for the rest of its time (at most 5 times),
# so K counts distinct crashing inputs. Exit status 1 when any target crashed.
# FUZZ_SEED=N fixes libFuzzer's random seed (default 0: a new seed each run; CI uses 1,
# so that its short run mutates the same way each time).
# To turn a crash into a regression test: minimise it (-minimize_crash=1, see
# tests/fuzz/README.md) and copy it to tests/fuzz/regressions/<target>/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:?usage: scripts/fuzz.sh SECONDS [TARGET...]}
shift
targets=("$@")
((${#targets[@]})) || targets=(exr_loader graph_json pass_mapping scene_json camera_json)

preset=asan
build=build/$preset
jobs=${JOBS:-$(nproc)}
if [[ ! -f $build/CMakeCache.txt ]] || ! grep -q '^INKWELL_FUZZ:BOOL=ON' "$build/CMakeCache.txt"; then
  cmake --preset "$preset" >/dev/null
fi
cmake --build "$build" -j"$jobs" --target "${targets[@]/#/fuzz_}" >/dev/null
bash tests/fuzz/gather_seeds.sh "$build/fuzz-seeds"

# Largest input per target: an EXR big enough for small real files; graphs, scenes,
# cameras and channel lists are text.
declare -A max_len=([exr_loader]=262144 [graph_json]=16384 [pass_mapping]=4096 [scene_json]=16384 [camera_json]=4096)
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/cmake/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1:suppressions=$PWD/cmake/ubsan.supp}
# One OIIO/OpenEXR thread: runs are reproducible and no pool is spun up per input.
export OPENIMAGEIO_OPTIONS=${OPENIMAGEIO_OPTIONS:-threads=1,exr_threads=-1}

# Crashing inputs written since the stamp: crash (signal, sanitizer report, failed
# FUZZ_CHECK), leak, timeout, oom. slow-unit-* files are not failures.
new_artifacts() {
  find "$artifacts" -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) \
       -newer "$stamp"
}

# One target for `seconds`: prints its summary line (and any artifacts); status 1 when it crashed.
fuzz_target() {
  local t=$1
  exe=$build/tests/fuzz/fuzz_$t
  corpus=$build/fuzz-corpus/$t
  artifacts=$build/fuzz-artifacts/$t
  log=$build/fuzz-logs/$t.log
  stamp=$build/fuzz-logs/$t.stamp
  mkdir -p "$corpus" "$artifacts" "$(dirname "$log")"
  : > "$log"
  touch "$stamp"
  sleep 1  # artifacts written from now on are newer than the stamp (1 s mtime granularity)
  execs=0 restarts=0 status=ok
  start=$(date +%s)
  deadline=$((start + seconds))
  while :; do
    left=$((deadline - $(date +%s)))
    ((left > 0)) || break
    found_before=$(new_artifacts | wc -l)
    rc=0
    "$exe" -max_total_time="$left" -seed="${FUZZ_SEED:-0}" -rss_limit_mb=2048 -malloc_limit_mb=2048 -timeout=25 \
      -max_len="${max_len[$t]}" -dict="tests/fuzz/dicts/$t.dict" -print_final_stats=1 \
      -artifact_prefix="$artifacts/" "$corpus" "$build/fuzz-seeds/$t" "tests/fuzz/regressions/$t" \
      >>"$log" 2>&1 || rc=$?
    # stat::number_of_executed_units is printed on a clean end and on a crash alike.
    n=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    execs=$((execs + ${n:-0}))
    ((rc != 0)) || break
    found=$(new_artifacts | wc -l)
    if ((found == 0)); then
      status="exit $rc without an artifact"  # libFuzzer did not start, or was killed
      break
    fi
    # A crash: go on for the rest of the time, unless the same input crashed again
    # (libFuzzer names artifacts by content, so nothing new was written).
    ((found > found_before)) || break
    restarts=$((restarts + 1))
    ((restarts < 5)) || break
    echo "--- restart $restarts after exit $rc ---" >>"$log"
  done
  took=$(($(date +%s) - start))
  crashes=$(new_artifacts | wc -l)
  slow=$(find "$artifacts" -type f -name 'slow-unit-*' -newer "$stamp" | wc -l)
  line="fuzz $t: $execs executions in $took s, $crashes crashes"
  ((slow == 0)) || line+=", $slow slow inputs kept"
  [[ $status == ok ]] || line+=" ($status)"
  echo "$line (log: $log)"
  if ((crashes > 0)) || [[ $status != ok ]]; then
    new_artifacts | sort | sed 's/^/  artifact: /'
    return 1
  fi
}

# Each target is one process on one core: run as many at once as there are jobs, and print
# their summaries in the order the targets were given.
summaries=$build/fuzz-logs/summaries
mkdir -p "$summaries"
rm -f "$summaries"/*
for i in "${!targets[@]}"; do
  { fuzz_target "${targets[$i]}" || touch "$summaries/$i.failed"; } >"$summaries/$i.txt" 2>&1 &
  while (($(jobs -rp | wc -l) >= jobs)); do wait -n || true; done
done
wait
failed=0
for i in "${!targets[@]}"; do
  cat "$summaries/$i.txt"
  [[ ! -e $summaries/$i.failed ]] || failed=1
done
exit "$failed"
