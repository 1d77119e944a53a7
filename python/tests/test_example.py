"""The example script runs (without plotting) and says what it did."""

import os
import subprocess
import sys

import fleetbed


def test_example_runs(source_dir, tmp_path):
    script = os.path.join(source_dir, "examples", "plan_and_run.py")
    # The package this test imports, by an absolute path: the script runs in another folder.
    package_dir = os.path.dirname(os.path.dirname(os.path.abspath(fleetbed.__file__)))
    env = {**os.environ, "PYTHONPATH": package_dir}
    out = subprocess.run([sys.executable, script, "--no-plot", "--out", str(tmp_path)],
                         check=True, capture_output=True, text=True, cwd=tmp_path, env=env)
    assert "plan: " in out.stdout and "run: " in out.stdout
    assert (tmp_path / "report.json").exists()
