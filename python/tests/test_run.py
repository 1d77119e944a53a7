"""fleetbed.run(): execution in Box2D, the report, the trace and the run folder."""

import csv

import fleetbed
import numpy as np
import pytest

HEAD_ON = {
    "name": "head-on",
    "world": {"bounds": [-10, -5, 10, 5]},
    "vehicles": [
        {"name": "east", "start": [-5, 0, 0], "goal": [5, 0, 0], "model": "agv"},
        {"name": "west", "start": [5, 0, 180], "goal": [-5, 0, 180], "model": "agv"},
    ],
}


def head_on_plan(scenario):
    """Both cars straight along y = 0 towards each other at 1 m/s: 10 m in 10 s, dt 0.5 s."""
    t = np.arange(21) * 0.5
    x = -5.0 + t  # 1 m/s
    zeros = np.zeros_like(t)
    east = np.column_stack([t, x, zeros, zeros])
    west = np.column_stack([t, -x, zeros, np.full_like(t, np.pi)])
    return fleetbed.Plan.from_arrays(scenario, {"east": east, "west": west})


def test_a_straight_head_on_plan_collides_exactly_once():
    s = fleetbed.Scenario.from_dict(HEAD_ON)
    plan = head_on_plan(s)
    run = fleetbed.run(s, plan)
    report = run.report
    assert report["collision_count"] == 1
    (collision,) = report["collisions"]
    assert collision["kind"] == "vehicle-vehicle"
    assert {collision["a"], collision["b"]} == {"east", "west"}
    # The fronts (0.6 m ahead of the centres) meet at x = 0, where the plan has them at
    # t = 4.4 s; the tracker starts from rest (1 m/s^2), so it may come a little later.
    assert collision["x"] == pytest.approx(0.0, abs=0.05)
    assert collision["y"] == pytest.approx(0.0, abs=0.05)
    assert 4.4 <= collision["t"] <= 5.5
    # Each car drives at most its max_speed (1.5 m/s) catching up with the schedule.
    assert 1.0 < collision["relative_speed"] <= 2 * 1.5
    assert report["success"] is False and run.success is False
    assert report["planner_choice"] == "external"

    # The checker sees the same contact before execution, once: the footprints, grown by
    # half the 0.05 m sample spacing each, first touch with the centres 1.2 + 0.05 m apart
    # at t = 4.375 s, and samples of at most 0.05 m motion (0.05 s at 1 m/s) show it by
    # 4.425 s. It overlaps for real (deeper than the spacing): they drive through each other.
    verdict = fleetbed.check(s, plan)
    overlaps = [v for v in verdict["violations"] if v["kind"] == "vehicle_overlap"]
    assert len(overlaps) == 1
    assert 4.375 <= overlaps[0]["t"] <= 4.425 + 1e-9
    assert overlaps[0]["amount"] > 0.05


def test_trace_is_a_view_of_the_run_and_saves_as_trace_csv(tmp_path):
    s = fleetbed.generate("antipodal", seed=5, vehicles=2)
    run = fleetbed.run(s, planner="straight")
    trace = run.trace
    assert trace.dtype.names == ("t", "vehicle", "x", "y", "heading", "speed", "steer",
                                 "steer_cmd", "speed_cmd")
    assert not trace.flags.writeable
    assert trace.base is not None  # no copy: the array looks into the run
    assert np.shares_memory(trace["x"], run.trace["x"])
    run.save(tmp_path)
    with open(tmp_path / "trace.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == len(trace)
    names = s.vehicles
    for row, sample in zip(rows, trace):
        assert names[sample["vehicle"]] == row["vehicle"]
        for field in ("t", "x", "y", "heading", "speed", "steer"):
            assert float(row[field]) == sample[field], field
    with open(tmp_path / "report.json") as f:
        import json
        saved = json.load(f)
    for key in ("collisions", "success", "vehicles", "plan_check"):
        assert saved[key] == run.report[key]


def test_run_matches_fleetbed_run(cli, tmp_path):
    s = fleetbed.generate("intersection", seed=11)
    (tmp_path / "s.yaml").write_text(s.to_yaml())
    cli("run", tmp_path / "s.yaml", "--planner", "straight", "--out", tmp_path / "cli")
    fleetbed.run(s, planner="straight").save(tmp_path / "py")
    for name in ("plan.csv", "trace.csv", "convergence.csv", "scenario.yaml"):
        assert (tmp_path / "py" / name).read_text() == (tmp_path / "cli" / name).read_text(), name


def test_a_run_that_cannot_execute_raises(scenario_path):
    s = fleetbed.Scenario.from_file(scenario_path("thesis-case-4.yaml"))  # point robots
    with pytest.raises(ValueError, match="vehicle-model"):
        fleetbed.run(s)
    assert fleetbed.run(s, vehicle_model="agv", max_iterations=5).report["status"] == "completed"


def test_render_writes_the_figures(tmp_path):
    s = fleetbed.generate("antipodal", seed=5, vehicles=2)
    run = fleetbed.run(s, planner="straight")
    outcome = run.render(tmp_path, video=False, figures=True, frames=True, fps=2, size=(320, 240))
    assert outcome["status"] == "ok"
    assert (tmp_path / "plan.png").exists() and (tmp_path / "frames").is_dir()
    assert outcome["frames"] > 0
