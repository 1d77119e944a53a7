"""Shared fixtures of the fleetbed Python tests (run by ctest as `python_module`).

ctest sets PYTHONPATH to the built package, FLEETBED_CLI to the `fleetbed` program built in
the same tree and FLEETBED_SOURCE_DIR to the repository; run by hand, they default to
build/ beside this folder.
"""

import os
import subprocess

import pytest

SOURCE_DIR = os.environ.get(
    "FLEETBED_SOURCE_DIR", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
)
CLI = os.environ.get("FLEETBED_CLI", os.path.join(SOURCE_DIR, "build", "app", "fleetbed"))


@pytest.fixture
def source_dir():
    return SOURCE_DIR


@pytest.fixture
def scenario_path():
    """The path of a scenario shipped in scenarios/."""
    return lambda name: os.path.join(SOURCE_DIR, "scenarios", name)


@pytest.fixture
def cli():
    """Runs the fleetbed program built in the same tree; returns the CompletedProcess."""
    if not os.path.exists(CLI):
        pytest.fail(f"the fleetbed program is not built: {CLI}")

    def run(*args, check=True):
        return subprocess.run([CLI, *map(str, args)], check=check, capture_output=True, text=True)

    return run
