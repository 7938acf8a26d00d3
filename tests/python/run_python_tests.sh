#!/usr/bin/env bash
# CTest's python_package_test: the Python package as a user installs it, then its pytest suite.
#   1. a fresh virtual environment in the build tree (BUILD/python_test/venv);
#   2. pip installs the build requirements declared in pyproject.toml, numpy and pytest, and (optional,
#      for the tests that need them) pycolmap, matplotlib, rerun-sdk (the `viz` extra: plucker.view) and
#      dask[distributed] with bokeh (the `distributed` extra: plucker.distributed);
#   3. `pip install .` from the repository root (scikit-build-core runs CMake with -DPLUCKER_PYTHON=ON);
#   4. pytest tests/python, with the C++ CLI named in the environment (PLUCKER_CLI) so that the tests
#      can compare Python's results with the C++ ones.
# Exit 77 (CTest: skipped) with a message when Python 3, venv or pip are missing or PyPI cannot be
# reached; any other failure fails the test.
#
# Speed: the wheel's CMake build directory is BUILD-python, beside BUILD and at the same depth, and
# build isolation is off (the venv path is stable), and the compiler is the C++ build's, so that ccache
# serves the libraries compiled by the C++ build and the bindings of the previous run; -j2 like the
# rest of the build.
set -euo pipefail
source_dir=$1
build_dir=$2
python=${3:-}
cli=${4:-}
compiler=${5:-}
shared_dir=${6:-}  # the VGG data (PLUCKER_SHARED_DIR), for the tests that read it

skip() {
  echo "python_package_test: SKIPPED: $*"
  exit 77
}
seconds() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$(seconds)" 'BEGIN { printf "%.1f", b - a }'; }

[ -n "$python" ] && [ -x "$python" ] || skip "no Python 3 interpreter was found when CMake configured the build"
"$python" -c 'import sys, venv, ensurepip; sys.exit(sys.version_info < (3, 9))' 2>/dev/null ||
  skip "$python is older than 3.9 or has no venv/ensurepip (Debian: apt-get install python3-venv; scripts/setup.sh does)"

work=$build_dir/python_test
wheel_build=$(dirname "$build_dir")/$(basename "$build_dir")-python
start=$(seconds)
rm -rf "$work/venv"
mkdir -p "$work"
"$python" -m venv "$work/venv" || skip "$python -m venv failed (Debian: apt-get install python3-venv)"
venv_python=$work/venv/bin/python
"$venv_python" -m pip --version >/dev/null 2>&1 || skip "the new virtual environment has no pip"
export PIP_DISABLE_PIP_VERSION_CHECK=1 PIP_NO_INPUT=1

# The build requirements exactly as pyproject.toml declares them (installed here because build
# isolation is off).
requirements=$("$venv_python" - "$source_dir/pyproject.toml" <<'PY'
import re, sys
text = open(sys.argv[1], encoding="utf-8").read()
block = re.search(r"^\[build-system\].*?^requires\s*=\s*\[(.*?)\]", text, re.S | re.M).group(1)
print(" ".join(re.findall(r'"([^"]+)"', block)))
PY
)
# shellcheck disable=SC2086
"$venv_python" -m pip install -q $requirements numpy pytest ||
  skip "pip could not install the build requirements ($requirements numpy pytest) from PyPI"
"$venv_python" -m pip install -q "pycolmap>=4,<5" matplotlib "rerun-sdk>=0.18" "dask[distributed]>=2023.1" "bokeh>=3.1" || {
  "$venv_python" -m pip install -q "pycolmap>=4,<5" ||
    echo "python_package_test: pycolmap could not be installed; its round-trip tests will skip"
  "$venv_python" -m pip install -q matplotlib ||
    echo "python_package_test: matplotlib could not be installed; the example's test will skip"
  "$venv_python" -m pip install -q "rerun-sdk>=0.18" ||
    echo "python_package_test: rerun-sdk could not be installed; the viewer's recording tests will skip"
  "$venv_python" -m pip install -q "dask[distributed]>=2023.1" "bokeh>=3.1" ||
    echo "python_package_test: dask[distributed] could not be installed; plucker.distributed's tests will skip"
}
setup_time=$(elapsed "$start")

# A compiler change makes CMake drop the cache (and the wheel's options with it): start that build afresh.
if [ -n "$compiler" ] && [ -f "$wheel_build/CMakeCache.txt" ] &&
   ! grep -qx "CMAKE_CXX_COMPILER:[A-Z]*=$compiler" "$wheel_build/CMakeCache.txt"; then
  rm -rf "$wheel_build"
fi
# --config-settings, not its short form -C, which pip only knows from 23.1 (a Debian 12 venv has 23.0.1).
start=$(seconds)
CMAKE_ARGS="${CMAKE_ARGS:-} ${compiler:+-DCMAKE_CXX_COMPILER=$compiler}" \
CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-2} \
  "$venv_python" -m pip install --no-build-isolation --config-settings=build-dir="$wheel_build" "$source_dir"
install_time=$(elapsed "$start")

start=$(seconds)
cd "$work"  # not the source tree: the tests must import the installed package
status=0
PLUCKER_CLI=$cli PLUCKER_SOURCE_DIR=$source_dir PLUCKER_SHARED_DIR=$shared_dir MPLBACKEND=Agg \
  "$venv_python" -m pytest -p no:cacheprovider -q "$source_dir/tests/python" || status=$?
echo "python_package_test: venv + requirements ${setup_time} s, pip install . ${install_time} s," \
     "pytest $(elapsed "$start") s"
exit $status
