#!/usr/bin/env bash
# The GL side's figures in one run, side by side on one machine state (STYLE.md §7: no test
# asserts a time): GLSL vs OpenCV Sobel with upload/readback, the G-buffer pass per format
# (draw, readback, decode) and the GLSL vs CPU ink, each at 960x540 and 1920x1080.
# Usage: bash bench/run_gl_benches.sh [build dir, default build/release] [shared data dir]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
data=${2:-${INKWELL_SHARED_DATA:-../shared/data}}
cmake --build "$build" -j"$(nproc)" --target inkwell_bench_gl_sobel inkwell_bench_gl_gbuffer inkwell_bench_gl_ink >/dev/null
echo "# $(date -u +%FT%TZ), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "## GLSL vs OpenCV Sobel"
"$build/bench/inkwell_bench_gl_sobel"
echo "## G-buffer pass per format"
"$build/bench/inkwell_bench_gl_gbuffer" "$data"
echo "## ink: CPU detect_ink vs GLSL gl::detect_ink"
"$build/bench/inkwell_bench_gl_ink" "$data"
