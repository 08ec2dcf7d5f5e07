#!/usr/bin/env bash
# Install inkwell's build and test dependencies from Debian 12's packages.
# Safe to run any number of times: it installs only what is missing.
set -euo pipefail

PACKAGES=(
  cmake g++ make pkg-config
  lld  # the linker (cmake/InkwellOptions.cmake: INKWELL_USE_LLD)
  libopenimageio-dev openimageio-tools libopenexr-dev libimath-dev
  libopencv-dev
  libosmesa6-dev libopenmesh-dev libglm-dev
  libcli11-dev nlohmann-json3-dev libtbb-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-opencv python3-numpy python3-openimageio  # tests: golden scoring, hostile_cli.py
  pybind11-dev python3-dev python3-pytest  # python/: the module inkwell and its pytest suite
  slurmctld slurmd slurm-client munge  # tests/farm: a one-node Slurm cluster (samples/farm)
  clang libclang-rt-14-dev  # the asan preset: ASan + UBSan + libFuzzer (scripts/asan.sh, scripts/fuzz.sh)
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" != 0 ]; then SUDO="sudo"; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
else
  echo "setup: all dependencies present"
fi
