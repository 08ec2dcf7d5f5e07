#!/usr/bin/env bash
# consumer_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 src=$2
work=$(mktemp -d /tmp/inkwell-install-XXXXXX)
trap 'rm -rf "$work"' EXIT

cmake --install "$build" --prefix "$work/prefix" >/dev/null
# The public headers must not drag in OpenCV or OIIO.
if grep -rlE '#include <(opencv2|OpenImageIO|nlohmann)' "$work/prefix/include/inkwell"; then
  echo "FAIL: a public header includes a private dependency"; exit 1
fi
cmake -S "$src/samples/embed" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" -j2 >/dev/null
"$work/build/embed_ink"
# The installed CLI runs from the prefix too (RPATH is relative).
"$work/prefix/bin/inkwell" --help >/dev/null
# The installed Python package imports from the prefix and finds its libraries there (its
# RPATH is relative too), when the build has the module.
for pkg in "$work"/prefix/lib/python3*/dist-packages; do
  [[ -d "$pkg/inkwell" ]] || continue
  (cd "$work" && PYTHONPATH="$pkg" /usr/bin/python3 -c \
    "import inkwell, sys; assert inkwell.__file__.startswith(sys.argv[1]), inkwell.__file__; inkwell.read_gbuffer(sys.argv[2])" \
    "$pkg" "$src/samples/gbuffers/suzanne_trio_480x270.exr")
  echo "install: the Python package imports from $pkg"
done
echo "install: consumer built and ran against $work/prefix"
