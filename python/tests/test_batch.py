"""fleetbed.batch(): the rows and summary of `fleetbed batch`."""

import csv

import fleetbed
import pytest

WALL = ("plan_wall_s", "sim_wall_s", "checksum")


def test_generator_batch_matches_fleetbed_batch(cli, tmp_path):
    summary, results = fleetbed.batch(generator="antipodal:vehicles=3", count=3, seed=20,
                                      planner="straight", jobs=2, out=tmp_path / "py")
    cli("batch", "--generator", "antipodal:vehicles=3", "--count", 3, "--seed", 20,
        "--planner", "straight", "--jobs", 2, "--out", tmp_path / "cli", "--quiet")
    with open(tmp_path / "cli" / "results.csv", newline="") as f:
        expected = list(csv.DictReader(f))
    assert [r["index"] for r in results] == [0, 1, 2]
    assert [r["seed"] for r in results] == [20, 21, 22]
    for row, cli_row in zip(results, expected):
        for column, text in cli_row.items():
            if column in WALL:
                continue
            assert fleetbed._cell(column, text) == row[column], column
    assert summary["runs"] == 3 and summary["complete"] is True
    assert summary["collision"]["count"] == sum(r["collisions"] > 0 for r in results)
    # The folder is the command's: the command resumes it with nothing left to do.
    out = cli("batch", "--generator", "antipodal:vehicles=3", "--count", 3, "--seed", 20,
              "--planner", "straight", "--out", tmp_path / "py", "--resume", "--quiet")
    assert "3 resumed, 0 executed" in out.stdout


def test_scenario_batch(tmp_path):
    scenarios = [fleetbed.generate("intersection", seed=s) for s in (1, 2)]
    summary, results = fleetbed.batch(scenarios=scenarios, planner="straight", out=tmp_path)
    assert [r["scenario"] for r in results] == [s.name for s in scenarios]
    assert all(isinstance(r["success"], bool) for r in results)
    assert summary["runs"] == 2


def test_batch_refuses_bad_requests(tmp_path):
    with pytest.raises(ValueError, match="either"):
        fleetbed.batch(out=tmp_path)
    with pytest.raises(fleetbed.ScenarioError, match="teleport"):
        fleetbed.batch(generator="teleport", count=1, out=tmp_path)
    with pytest.raises(fleetbed.ScenarioError, match="planner.bogus"):
        fleetbed.batch(generator="antipodal", count=1, set={"planner.bogus": 1}, out=tmp_path)
