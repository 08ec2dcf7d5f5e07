#!/usr/bin/env bash
# The farm test: a one-node Slurm cluster on localhost (samples/farm/local_cluster.sh) inks a
# 24-frame sequence as an array of 4 tasks (samples/farm/inkwell_array.sbatch), and
#  1. every frame is byte for byte the frame of one single-process run;
#  2. a damaged frame fails its task: the job's exit code is non-zero, the task's log names the
#     frame and its file, no output (nor any temporary) is left for it, the other frames are done;
#  3. the same job submitted again once the frame is repaired resumes: finished frames are
#     skipped (the log says so), the repaired one is inked, and all 24 match the single run.
# Usage: slurm_farm_test.sh INKWELL_CLI. Skips (77) without root or Slurm; fails under CI=true.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
inkwell="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
skip() {
  if [[ "${CI:-}" == true ]]; then echo "FAIL (CI=true, so no skip): $1" >&2; exit 1; fi
  echo "SKIP: $1" >&2; exit 77
}
[[ "$(id -u)" == 0 ]] || skip "needs root to start slurmd"
for tool in munged slurmctld slurmd sbatch scontrol; do
  command -v "$tool" >/dev/null || skip "$tool is missing (bash scripts/setup.sh installs Slurm and munge)"
done
work="$(mktemp -d)"
cluster="$work/cluster"
cleanup() { bash "$root/samples/farm/local_cluster.sh" stop "$cluster"; rm -rf "$work"; }
trap cleanup EXIT
fail() { echo "FAIL: $1" >&2; for f in "$cluster"/log/*.log "$work"/job/*.err; do [[ -f "$f" ]] && { echo "--- $f" >&2; tail -n 5 "$f" >&2; }; done; exit 1; }

INKWELL="$inkwell" bash "$root/samples/farm/make_frames.sh" "$work/in" 24 160x90 >/dev/null
mkdir -p "$work/single"
"$inkwell" composite "$work/in/bunny.####.exr" --frames 1-24 -o "$work/single/ink.####.png" 2>/dev/null
eval "$(bash "$root/samples/farm/local_cluster.sh" start "$cluster")"
export INKWELL="$inkwell"
mkdir -p "$work/job"

# Submits the array and waits; echoes the job's exit code (the highest of its tasks).
submit() {
  local rc=0
  (cd "$work/job" && timeout 120 sbatch --quiet --wait --array=1-4 "$root/samples/farm/inkwell_array.sbatch" \
     "$work/in/bunny.####.exr" 1-24 "$work/farm/ink.####.png") || rc=$?
  echo "$rc"
}
same_as_single() {  # frames "$@" are byte for byte the single run's
  local f name
  for f in "$@"; do
    name="$(printf 'ink.%04d.png' "$f")"
    cmp -s "$work/single/$name" "$work/farm/$name" || fail "frame $f differs from the single-process run (or is missing)"
  done
}
log_status() {  # the status of frame $1 in the last log line naming it
  cat "$work"/farm/inkwell-frames.*.jsonl | /usr/bin/python3 -c '
import json, sys
lines = [json.loads(l) for l in sys.stdin if l.strip()]
hit = [l for l in lines if l["frame"] == int(sys.argv[1])]
print(hit[-1]["status"] if hit else "none", hit[-1].get("error", "") if hit else "")' "$1"
}

# 1. The whole sequence on the farm.
rc="$(submit)"
[[ "$rc" == 0 ]] || fail "the array job exited $rc"
same_as_single $(seq 24)
echo "farm: 24 frames from 4 array tasks are byte for byte the single-process run"

# 2. Frame 7 damaged (half its bytes) and the job submitted over a fresh output folder.
rm -rf "$work/farm"
cp "$work/in/bunny.0007.exr" "$work/good.exr"
head -c "$(($(stat -c %s "$work/good.exr") / 2))" "$work/good.exr" > "$work/in/bunny.0007.exr"
rc="$(submit)"
[[ "$rc" != 0 ]] || fail "a damaged frame left the job's exit code 0"
read -r status error <<<"$(log_status 7)"
[[ "$status" == failed ]] || fail "frame 7's log status is '$status', not failed"
[[ "$error" == *bunny.0007.exr* ]] || fail "frame 7's logged error does not name its file: $error"
grep -q "bunny.0007.exr" "$work"/job/inkwell-*.err || fail "no task's stderr names bunny.0007.exr"
[[ ! -e "$work/farm/ink.0007.png" ]] || fail "the failed frame left an output"
extra="$(cd "$work/farm" && ls -A | grep -Ev '^(ink\.[0-9]{4}\.png|inkwell-frames\.[1-4]-of-4\.jsonl)$' || true)"
[[ -z "$extra" ]] || fail "files left behind in the output folder: $extra"
same_as_single $(seq 6) $(seq 8 24)
echo "farm: a damaged frame fails the job (exit $rc), is named in the log ($error), leaves nothing"

# 3. Repaired and submitted again: resumes.
cp "$work/good.exr" "$work/in/bunny.0007.exr"
rc="$(submit)"
[[ "$rc" == 0 ]] || fail "the re-submitted job exited $rc"
read -r status _ <<<"$(log_status 7)"
[[ "$status" == ok ]] || fail "the repaired frame 7 logged '$status'"
read -r status _ <<<"$(log_status 12)"
[[ "$status" == skipped ]] || fail "finished frame 12 was not skipped on resume ('$status')"
same_as_single $(seq 24)
echo "farm: the re-submitted job skipped the finished frames and inked the repaired one"
