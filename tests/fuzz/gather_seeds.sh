#!/usr/bin/env bash
# gather_seeds.sh OUT: build the seed corpora of the fuzz targets in OUT/<target>/.
#   exr_loader   the committed seeds, every file of ../shared/data/openexr-images
#                up to 256 KiB (Damaged/ included), and 24x16 cuts of two scene
#                G-buffers (Blender layer names) written by oiiotool in every
#                EXR compression, tiled, half, with a data window smaller than the
#                display window, and as two parts.
#   graph_json   the committed seeds and samples/graphs/*.json.
#   pass_mapping the committed seeds and, for every shared EXR whose header
#                iinfo reads, its channel names (all parts) under each preset.
#   scene_json   the committed seeds, samples/scenes/*.json and tests/scenes/*/scene.json.
#   camera_json  the committed seeds, samples/gbuffers/*.camera.json and every shared
#                scene's camera.json.
# Large binaries stay out of git: only OUT is written. Without ../shared the
# committed seeds alone are gathered (a failure under CI=true, as for the tests
# that need the data). Prints one line per target with the seed count.
set -euo pipefail
out=${1:?usage: gather_seeds.sh OUT_DIR}
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
shared=${INKWELL_SHARED_DATA:-$src/../shared/data}
targets=(exr_loader graph_json pass_mapping scene_json camera_json)
max_exr=262144  # the exr_loader's -max_len in scripts/fuzz.sh and tests/fuzz/CMakeLists.txt

for t in "${targets[@]}"; do
  rm -rf "${out:?}/$t"
  mkdir -p "$out/$t"
  if compgen -G "$here/seeds/$t/*" >/dev/null; then cp "$here/seeds/$t/"* "$out/$t/"; fi
done

have_shared=1
if [[ ! -d $shared/openexr-images ]]; then
  have_shared=0
  if [[ ${CI:-} == true ]]; then
    echo "gather_seeds: CI=true but the shared data is missing ($shared)" >&2
    exit 1
  fi
  echo "gather_seeds: no shared data at $shared: committed seeds only"
fi

# Flattened name: openexr-images/Damaged/x -> openexr-images_Damaged_x.
flat() { local rel=${1#"$shared"/}; printf '%s' "${rel//\//_}"; }

# exr_loader ---------------------------------------------------------------
if ((have_shared)); then
  while IFS= read -r -d '' f; do
    cp "$f" "$out/exr_loader/$(flat "$f")"
  done < <(find "$shared/openexr-images" -type f -size -$((max_exr + 1))c -print0)
  if command -v oiiotool >/dev/null; then
    # One read of each scene file; every variant comes from its small cut, all
    # compressions from one oiiotool run (its start-up dominates).
    tmp=$(mktemp -d)
    trap 'rm -rf "$tmp"' EXIT
    for g in "$shared/scenes/far/gbuffer.exr" "$src/samples/gbuffers/suzanne_trio_480x270.exr"; do
      [[ -f $g ]] || continue
      name=$(basename "$(dirname "$g")")
      [[ $name == gbuffers ]] && name=suzanne_small
      c0=$tmp/$name.exr
      d=$out/exr_loader/cut_$name
      oiiotool --nosoftwareattrib "$g" --cut 24x16+$(($(iinfo "$g" | awk '{print $3}') / 2 - 12))+100 --compression none -o "$c0"
      args=()
      for c in none rle zips zip piz pxr24 b44 b44a dwaa dwab; do args+=(--compression "$c" -o "${d}_$c.exr"); done
      oiiotool --nosoftwareattrib "$c0" "${args[@]}" -d half --compression zip -o "${d}_half.exr" \
               --tile 16 16 --compression piz -o "${d}_tiled.exr"
      oiiotool --nosoftwareattrib "$c0" --crop 20x12+2+2 -o "${d}_datawindow.exr"
      oiiotool --nosoftwareattrib "$c0" --ch ViewLayer.Depth.Z,ViewLayer.Normal.X,ViewLayer.Normal.Y,ViewLayer.Normal.Z \
               "$c0" --ch ViewLayer.Combined.R,ViewLayer.Combined.G,ViewLayer.Combined.B,ViewLayer.Combined.A \
               --siappend -o "${d}_twoparts.exr"
    done
  else
    echo "gather_seeds: no oiiotool (Debian: openimageio-tools): no cut scene G-buffers"
  fi
fi

# graph_json ---------------------------------------------------------------
cp "$src"/samples/graphs/*.json "$out/graph_json/"

# pass_mapping -------------------------------------------------------------
# One seed per channel list and preset: "PRESET\nCH1\nCH2...\n".
# One iinfo run for all files (headers only, every part).
if ((have_shared)) && command -v iinfo >/dev/null; then
  lists=$(find "$shared/openexr-images" "$shared/scenes" -type f -name '*.exr' -print0 | sort -z |
          xargs -0 iinfo -v -a 2>/dev/null |
          awk '/^[^ ]/ { file = $1 } /^ *channel list: / { sub(/^ *channel list: /, ""); gsub(/ \([a-z0-9]+\)/, "");
                                                         n = split($0, c, ", "); for (i = 1; i <= n; ++i) print file "\t" c[i] }') || true
  for f in $(cut -f1 <<<"$lists" | sort -u); do
    names=$(awk -F'\t' -v f="$f" '$1 == f { print $2 }' <<<"$lists")
    for preset in "" blender arnold nuke generic; do
      printf '%s\n%s\n' "$preset" "$names" > "$out/pass_mapping/$(flat "$f")${preset:+.$preset}.txt"
    done
  done
fi

# scene_json, camera_json ----------------------------------------------------
cp "$src"/samples/scenes/*.json "$out/scene_json/"
for f in "$src"/tests/scenes/*/scene.json; do cp "$f" "$out/scene_json/$(basename "$(dirname "$f")").json"; done
cp "$src"/samples/gbuffers/*.camera.json "$out/camera_json/"
if ((have_shared)); then
  for f in "$shared"/scenes/*/camera.json; do cp "$f" "$out/camera_json/$(basename "$(dirname "$f")").json"; done
fi

for t in "${targets[@]}"; do
  echo "gather_seeds: $t: $(find "$out/$t" -type f | wc -l) seeds in $out/$t"
done
