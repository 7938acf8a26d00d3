#!/usr/bin/env bash
# Installs missing dependencies, configures (Release, Ninja) and builds plucker into build/.
# The command-line tool lands at build/bin/plucker.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2
