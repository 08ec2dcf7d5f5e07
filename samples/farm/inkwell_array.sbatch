#!/usr/bin/env bash
# One Slurm array task inks its shard of a frame sequence. Submit the whole shot as an array
# of N tasks; task K of N runs the K-th of N contiguous chunks of the frame list:
#   sbatch --array=1-N samples/farm/inkwell_array.sbatch IN.####.exr FRAMES OUT.####.png [OPTIONS...]
# e.g. sbatch --array=1-4 samples/farm/inkwell_array.sbatch shot.####.exr 1-480 ink/out.####.png \
#        --set ink.preset=gooch
# OPTIONS go to `inkwell composite` unchanged. INKWELL names the CLI (default: `inkwell` on PATH);
# sbatch passes the environment on. Each task writes its per-frame log (JSON lines: frame, input,
# output, status, seconds, error) next to the outputs: OUT_DIR/inkwell-frames.K-of-N.jsonl.
# A re-queued or re-submitted task resumes: --skip-existing skips every finished frame, and a
# frame's output only appears, renamed from a temporary, once it is complete. A failed frame is
# named in the log and on stderr (the task's .err file), and the task exits non-zero (3 bad
# input, 4 internal error), so `sbatch --wait` and the job's state say FAILED.
#SBATCH --job-name=inkwell
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --output=inkwell-%A_%a.out
#SBATCH --error=inkwell-%A_%a.err
set -euo pipefail
if (($# < 3)); then
  echo "inkwell_array.sbatch: usage: sbatch --array=1-N $0 IN.####.exr FRAMES OUT.####.png [OPTIONS...]" >&2
  exit 2
fi
if [[ -z "${SLURM_ARRAY_TASK_ID:-}" || -z "${SLURM_ARRAY_TASK_COUNT:-}" ]]; then
  echo "inkwell_array.sbatch: not an array task (submit with sbatch --array=1-N)" >&2
  exit 2
fi
in="$1" frames="$2" out="$3"
shift 3
# Task ids need not start at 1 (--array=0-3) and are contiguous here: the shard is the task's
# place in the array. --array with a step or a list (1,5,9) is refused: shards would be lost.
min="${SLURM_ARRAY_TASK_MIN:-1}" max="${SLURM_ARRAY_TASK_MAX:-$SLURM_ARRAY_TASK_COUNT}"
n="$SLURM_ARRAY_TASK_COUNT"
if ((max - min + 1 != n)); then
  echo "inkwell_array.sbatch: the array must be one contiguous range (--array=1-N), got ids $min..$max for $n tasks" >&2
  exit 2
fi
k=$((SLURM_ARRAY_TASK_ID - min + 1))
log_dir="$(dirname "$out")"
mkdir -p "$log_dir"
exec "${INKWELL:-inkwell}" composite "$in" --frames "$frames" --shard "$k/$n" -o "$out" \
  --skip-existing --frame-log "$log_dir/inkwell-frames.$k-of-$n.jsonl" "$@"
