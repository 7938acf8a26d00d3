#!/usr/bin/env bash
# Runs every ```sh block of docs/tutorial.md, in order, in one shell, then checks what the tutorial
# promises (files exist, the map is non-trivial, the COLMAP model is untouched). CTest's tutorial_test.
#   run_tutorial.sh TUTORIAL.md BIN_DIR VGG_HOUSE_DIR
# Exit 77 (CTest: skipped) when the VGG house or colmap is absent, with the reason on stdout.
set -euo pipefail
tutorial="$1" bin_dir="$2" house="$3"

if [[ ! -d "$house/images" ]]; then
  echo "SKIPPED: the VGG model house is not at $house (it is third-party data outside the repository)"
  exit 77
fi
if ! command -v colmap >/dev/null; then
  echo "SKIPPED: colmap is not installed (scripts/setup.sh installs it)"
  exit 77
fi

# The tutorial's commands, nothing else: the fenced blocks opened by ```sh.
commands="$(awk '/^```sh$/ {on = 1; next} /^```/ {on = 0} on' "$tutorial")"
if [[ -z "$commands" ]]; then
  echo "FAILED: no \`\`\`sh blocks in $tutorial"
  exit 1
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# The tutorial's variables, pointed at this build and this data (its defaults assume the clone's top).
export PATH="$bin_dir:$PATH" IMAGES="$house/images" VGG="$house" WORK="$work/tutorial"

(
  set -euxo pipefail
  eval "$commands"
)

fail() { echo "FAILED: $*"; exit 1; }
cd "$WORK"
lines=$(grep -vc '^#' lines/lines3D.txt || true)
(( lines >= 100 )) || fail "map-lines made $lines lines from the COLMAP model (expected well over 100)"
for f in refined/lines3D.txt lines.png lines.ply overlay/house.000.pgm.png refined_evaluation.json \
         vgg_lines_evaluation.json; do
  [[ -s "$f" ]] || fail "the tutorial promises $f"
done
head -c 8 lines.png | od -An -tx1 | grep -q '89 50 4e 47' || fail "lines.png is not a PNG"
grep -q '"plucker_version"' refined_evaluation.json || fail "the evaluation does not say what produced it"
# map-lines never writes into its input: the COLMAP model is as COLMAP wrote it.
[[ "$(ls sparse/0 | sort | tr '\n' ' ')" == "cameras.bin images.bin points3D.bin project.ini " ]] ||
  fail "sparse/0 changed: $(ls sparse/0)"
echo "tutorial: every command ran; $lines lines from COLMAP's model"
