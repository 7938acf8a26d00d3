"""Shared fixtures for the Python package's tests.

The tests import the installed package (run_python_tests.sh installs it into a fresh venv). Tests that
compare with the C++ command line need its path in PLUCKER_CLI (CTest sets it) and skip without it.
"""

import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("PLUCKER_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
PLANES = SOURCE_DIR / "data" / "planes"


@pytest.fixture(scope="session")
def planes_input():
    """data/planes/input: the simulated two-wall scene with line tracks still to triangulate."""
    if not (PLANES / "input" / "cameras.txt").exists():
        pytest.skip(f"{PLANES} not found (set PLUCKER_SOURCE_DIR to the repository root)")
    return PLANES / "input"


@pytest.fixture(scope="session")
def planes_reference(planes_input):
    return planes_input.parent / "reference"


@pytest.fixture(scope="session")
def cli():
    """Runs the C++ command line: cli("triangulate", "--input", ...)."""
    path = os.environ.get("PLUCKER_CLI", "")
    if not path or not os.access(path, os.X_OK):
        pytest.skip("PLUCKER_CLI does not name the plucker executable (CTest's python_package_test sets it)")

    def run(*args):
        result = subprocess.run([path, *map(str, args)], capture_output=True, text=True)
        assert result.returncode == 0, f"plucker {' '.join(map(str, args))} failed:\n{result.stdout}\n{result.stderr}"
        return result

    return run
