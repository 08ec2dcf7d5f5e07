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
echo "install: consumer built and ran against $work/prefix"
