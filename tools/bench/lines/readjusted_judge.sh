#!/usr/bin/env bash
# A second judge of line tracks on VGG's house, for `plucker_line_bench house --judge OUT/judge`:
# VGG's annotated segments and line tracks, triangulated (ml) under VGG's corner tracks re-adjusted by
# COLMAP with one SIMPLE_RADIAL camera (tools/bench/hybrid/vgg_readjusted_reference.py;
# docs/line_matching.md, "A second judge").
#
#   tools/bench/lines/readjusted_judge.sh OUT [--shared DIR] [--plucker BIN] [--python PY]
#
# Needs colmap (Debian's 3.8 runs with QT_QPA_PLATFORM=offscreen) and a Python with numpy.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
out="${1:?usage: readjusted_judge.sh OUT [--shared DIR] [--plucker BIN] [--python PY]}"
shift
shared="$root/../shared" plucker="$root/build/bin/plucker" python=python3
while [[ $# -gt 0 ]]; do
  case "$1" in
    --shared) shared="$2"; shift 2 ;;
    --plucker) plucker="$2"; shift 2 ;;
    --python) python="$2"; shift 2 ;;
    *) echo "readjusted_judge.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
vgg="$shared/data/vgg/model_house"
[[ -d "$vgg/2D" && -d "$vgg/3D" ]] || { echo "readjusted_judge.sh: no VGG house at $vgg" >&2; exit 1; }
command -v colmap > /dev/null || { echo "readjusted_judge.sh: colmap is not on PATH" >&2; exit 1; }
rm -rf "$out"
mkdir -p "$out/adjusted" "$out/text"
hybrid="$root/tools/bench/hybrid"
"$python" "$hybrid/vgg_readjusted_reference.py" --vgg "$vgg" --output "$out/start"
export QT_QPA_PLATFORM=offscreen
colmap bundle_adjuster --input_path "$out/start" --output_path "$out/adjusted" \
  --BundleAdjustment.refine_focal_length 1 --BundleAdjustment.refine_principal_point 1 \
  --BundleAdjustment.refine_extra_params 1 --BundleAdjustment.max_num_iterations 200 > "$out/bundle_adjuster.log" 2>&1
colmap model_converter --input_path "$out/adjusted" --output_path "$out/text" --output_type TXT
"$python" "$hybrid/vgg_readjusted_reference.py" --vgg "$vgg" --output "$out/text" --line-tracks
"$plucker" triangulate --quiet --input "$out/text" --output "$out/judge" --lines ml
echo "readjusted_judge.sh: the judge is $out/judge ($(grep -c -v '^#' "$out/judge/lines3D.txt") lines)"
