#!/usr/bin/env bash
# Quick start: install dependencies, build in Release, ink the built-in sample.
# Writes build/quickstart/inked.png (beauty + ink lines) and lines.png (ink alone).
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh
cmake --preset release -DINKWELL_BUILD_TESTS=OFF >/dev/null
cmake --build --preset release -j"$(nproc)" --target inkwell
# The Python module, when pybind11 is there (setup.sh installs it), made importable as an
# editable install: a .pth file in Debian Python's site folder names build/release/python
# (delete inkwell-build.pth to undo; `cmake --install build/release` installs it properly).
if cmake --build --preset release -j"$(nproc)" --target inkwell_python >/dev/null 2>&1; then
  if [ "$(id -u)" = 0 ]; then
    site="$(/usr/bin/python3 -c 'import site; print(site.getsitepackages()[0])')"
  else
    site="$(/usr/bin/python3 -m site --user-site)"
  fi
  mkdir -p "$site" && echo "$(pwd)/build/release/python" > "$site/inkwell-build.pth"
  /usr/bin/python3 -c "import inkwell" && echo "quickstart: python3 -c 'import inkwell' works ($site/inkwell-build.pth)"
else
  echo "quickstart: the Python module was not built (see cmake --build --preset release --target inkwell_python)"
fi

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
