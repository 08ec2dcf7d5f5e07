#!/usr/bin/env bash
# Quick start: install dependencies, build in Release, ink the built-in sample.
# Writes build/quickstart/inked.png (beauty + ink lines) and lines.png (ink alone).
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh
cmake --preset release -DINKWELL_BUILD_TESTS=OFF >/dev/null
cmake --build --preset release -j"$(nproc)" --target inkwell

mkdir -p build/quickstart
sample=samples/gbuffers/suzanne_trio_480x270.exr
camera=samples/gbuffers/suzanne_trio_480x270.camera.json
./build/release/compositor/inkwell composite "$sample" --camera "$camera" -o build/quickstart/inked.png
./build/release/compositor/inkwell composite "$sample" --camera "$camera" -o build/quickstart/lines.png --output ink
# A mesh scene drawn by the toon pass on the CPU's OpenGL (OSMesa) with the same inks on top.
./build/release/compositor/inkwell render samples/scenes/trio.json --graph samples/graphs/toon_scene.json \
  -o build/quickstart/toon.png
# The bunny with shells-and-fins fur over cel shading, inked on the fur's own G-buffer.
./build/release/compositor/inkwell render samples/fur_bunny.json -o build/quickstart/fur.png
echo "quickstart: inked image at $(pwd)/build/quickstart/inked.png (ink alone: lines.png; toon render: toon.png;" \
     "fur: fur.png)"
