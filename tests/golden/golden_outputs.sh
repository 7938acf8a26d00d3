#!/usr/bin/env bash
# The outputs of the main subcommands, byte for byte: `run`, `refine`, `evaluate` on data/planes and, when
# the VGG house is there, `map-lines`, `run` (its tracks, and `run --images` on the model without them)
# and `evaluate` on it. Every file written is hashed and compared with tests/golden/outputs.sha256, so a
# refactoring that changes a number anywhere fails here, naming the file. A deliberate change of output
# (a better matcher, a new default) regenerates the list with --update and says so in its commit.
#   golden_outputs.sh PLUCKER_BIN SOURCE_DIR SHARED_DIR [--update]
# Floating-point results are those of this build's compiler and flags (GCC, Release): the sanitizer
# build (clang) does not run this test.
set -euo pipefail
plucker="$(realpath "$1")" source_dir="$(realpath "$2")" shared_dir="$(realpath -m "$3")" update="${4:-}"
expected="$source_dir/tests/golden/outputs.sha256"
house="$shared_dir/data/vgg/model_house"

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
q=(--quiet)

# data/planes: the simulated pair (input has tracks, reference beside it).
mkdir -p planes && cp -r "$source_dir/data/planes/input" "$source_dir/data/planes/reference" planes/
"$plucker" run --input planes/input --output planes_run "${q[@]}" >/dev/null
# One thread: Ceres's multithreaded Schur elimination sums the reduced camera system in a varying
# order, so with poses free a refinement on 2 threads differs between runs in the last digit or two.
"$plucker" refine --input planes_run --output planes_refine --refine-poses --threads 1 "${q[@]}" >/dev/null
"$plucker" evaluate --reference planes/reference --estimate planes_refine --json planes_evaluate.json >/dev/null
rm -rf planes

if [[ -d "$house/images" ]]; then
  "$plucker" import-vgg --input "$house" --output vgg --quiet >/dev/null
  "$plucker" map-lines --input vgg/input --images "$house/images" --output house_map "${q[@]}" >/dev/null
  "$plucker" run --input vgg/input --output house_run "${q[@]}" >/dev/null
  "$plucker" evaluate --reference vgg/reference --estimate house_map --json house_map_evaluate.json >/dev/null
  # The house without its line tracks: `run --images` maps lines first.
  mkdir -p nolines/input
  cp vgg/input/cameras.txt vgg/input/images.txt vgg/input/points3D.txt nolines/input/
  [[ -f vgg/input/image_maps.txt ]] && cp vgg/input/image_maps.txt nolines/input/
  cp -r vgg/reference nolines/reference
  "$plucker" run --input nolines/input --images "$house/images" --output house_run_images "${q[@]}" >/dev/null
  rm -rf vgg nolines
else
  echo "note: the VGG house is not at $house: only data/planes is checked"
fi

actual="$work/actual.sha256"
find . -type f ! -name actual.sha256 ! -name '.plucker-lock' ! -name '.*.lock' -printf '%P\n' | LC_ALL=C sort | while read -r f; do
  sha256sum "$f"
done >"$actual"

if [[ "$update" == "--update" ]]; then
  cp "$actual" "$expected"
  echo "wrote $expected ($(wc -l <"$actual") files)"
  exit 0
fi
[[ -f "$expected" ]] || { echo "FAILED: $expected is missing (run with --update)"; exit 1; }
# Compare only the files this run could make (without the VGG house, its part of the list is not checked).
failed=0
while read -r digest file; do
  want=$(awk -v f="$file" '$2 == f {print $1}' "$expected")
  if [[ -z "$want" ]]; then
    echo "FAILED: $file is written but not in $expected"; failed=1
  elif [[ "$want" != "$digest" ]]; then
    echo "FAILED: $file differs from the recorded output"; failed=1
  fi
done <"$actual"
while read -r digest file; do
  if [[ ! -f "$file" ]] && { [[ -d "$house/images" ]] || [[ "$file" != house* ]]; }; then
    echo "FAILED: $file is in $expected but was not written"; failed=1
  fi
done <"$expected"
(( failed == 0 )) && echo "all $(wc -l <"$actual") output files are as recorded"
exit $failed
