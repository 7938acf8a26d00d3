#!/usr/bin/env bash
# Installs plucker's build and test dependencies from Debian packages (only those that are missing).
# Runs as root, or through sudo when it is available.
#   scripts/setup.sh           everything the build, the tests, the fuzzers and the Python test use
#   scripts/setup.sh --tool    only what configuring and building the library and tools needs (the
#                              Quick start's first command: no COLMAP, clang or Python headers)
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache
  libeigen3-dev libceres-dev libgtest-dev libbenchmark-dev  # GoogleTest and Benchmark: CMake looks for them
  libcli11-dev nlohmann-json3-dev  # tools/plucker: the argument parser and the evaluation JSON (header-only)
  libopencv-dev libopencv-contrib-dev  # plugins/opencv: detect-lines (ximgproc, line_descriptor), overlay
)
if [ "${1:-}" != "--tool" ]; then
  packages+=(
  colmap  # only for tests/colmap_interop_test.cc (skipped without it): COLMAP 3.8 converts plucker's models
  clang libfuzzer-14-dev libclang-rt-14-dev  # scripts/fuzz.sh: libFuzzer harnesses, ASan + UBSan build
  clang-format-14  # tests/style (format_test): the tree is formatted with .clang-format
  python3-dev python3-venv  # only for the Python package (pip install .) and its test (skipped without them)
  )
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "setup: installing ${missing[*]}" >&2
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
