#!/usr/bin/env bash
# One command for the accuracy/time report: builds the CLI and the benches (Release), installs
# python3-matplotlib if missing (the plots), and writes report/README.md with its PNG plots.
# Usage: bash bench/report.sh [--frames N] [--data DIR] (arguments go to bench/report.py)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
if ! /usr/bin/python3 -c "import matplotlib, OpenImageIO" 2>/dev/null; then
  SUDO=""
  if [ "$(id -u)" != 0 ]; then SUDO="sudo"; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq python3-matplotlib python3-openimageio >/dev/null
fi
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)" --target inkwell inkwell_bench_silhouette inkwell_bench_fur \
  inkwell_bench_ink_floor inkwell_bench_gpu_chain
/usr/bin/python3 bench/report.py --build build/release "$@"
