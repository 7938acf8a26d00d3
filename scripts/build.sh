#!/usr/bin/env bash
# Installs missing dependencies, configures (Release, Ninja) and builds plucker into build/.
# The command-line tool lands at build/bin/plucker.
#   scripts/build.sh           every target (library, tools, benchmarks, tests), every test dependency
#   scripts/build.sh TARGET…   only these targets (e.g. `plucker`, the Quick start's first command) and
#                              only the packages the build needs (scripts/setup.sh --tool)
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -gt 0 ]; then
  scripts/setup.sh --tool
else
  scripts/setup.sh
fi
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
if [ $# -gt 0 ]; then
  cmake --build build -j2 --target "$@"
else
  cmake --build build -j2
fi
