"""fleetbed.plan(), Plan.arrays(), Plan.from_arrays() and check(): the same numbers as the
command line, bit for bit."""

import csv
import os
import threading
import time

import fleetbed
import numpy as np
import pytest


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def plan_csv_arrays(path):
    """plan.csv as {vehicle: rows t, x, y, heading, curvature, direction}, parsed exactly."""
    rows = {}
    for r in read_csv(path):
        rows.setdefault(r["vehicle"], []).append(
            [float(r[c]) for c in ("t", "x", "y", "heading", "curvature", "direction")]
        )
    return {name: np.array(v) for name, v in rows.items()}


@pytest.mark.parametrize("interference", [None, "unit"])
def test_thesis_case_4_matches_fleetbed_plan_bit_for_bit(cli, scenario_path, tmp_path,
                                                         interference):
    path = scenario_path("thesis-case-4.yaml")
    args = ["plan", path, "--out", tmp_path]
    if interference:
        args += ["--interference", interference]
    cli(*args)

    plan = fleetbed.plan(fleetbed.Scenario.from_file(path), interference=interference)
    assert plan.status in ("converged", "max_iterations")
    assert plan.vehicles == ["r1", "r2"]
    with open(tmp_path / "plan.csv") as f:
        assert plan.to_csv() == f.read()
    expected = plan_csv_arrays(tmp_path / "plan.csv")
    arrays = plan.arrays()
    assert list(arrays) == ["r1", "r2"]
    for name, rows in expected.items():
        assert arrays[name].shape == rows.shape
        assert np.array_equal(arrays[name], rows), name  # exact, not approximate

    history = read_csv(tmp_path / "convergence.csv")
    convergence = plan.convergence
    assert len(convergence["grad_norm"]) == len(history) == plan.iterations + 1
    for column in ("grad_norm", "cost_total", "cost_smooth", "cost_obstacle",
                   "cost_interference", "cost_curvature", "cost_speed"):
        assert np.array_equal(convergence[column], [float(r[column]) for r in history]), column
    assert np.array_equal(convergence["iteration"], [int(r["iteration"]) for r in history])


def test_a_plan_from_its_own_arrays_is_the_same_plan(scenario_path):
    s = fleetbed.generate("intersection", seed=4)
    plan = fleetbed.plan(s, planner="straight")
    again = fleetbed.Plan.from_arrays(s, plan.arrays())
    assert again.status == "external"
    for name, rows in plan.arrays().items():
        assert np.array_equal(again.arrays()[name], rows)
    assert fleetbed.check(s, again) == fleetbed.check(s, plan)


def test_from_arrays_refuses_bad_arrays():
    s = fleetbed.generate("antipodal", seed=1, vehicles=2)
    plan = fleetbed.plan(s, planner="straight")
    arrays = plan.arrays()
    name = s.vehicles[0]
    with pytest.raises(ValueError, match="shape"):
        fleetbed.Plan.from_arrays(s, {**arrays, name: arrays[name][:, :3]})
    broken = arrays[name].copy()
    broken[2, 1] = np.nan
    with pytest.raises(ValueError, match=f"{name}: row 2, column 1 is not finite"):
        fleetbed.Plan.from_arrays(s, {**arrays, name: broken})
    with pytest.raises(ValueError, match=s.vehicles[1]):  # every vehicle needs a plan
        fleetbed.Plan.from_arrays(s, {name: arrays[name]})
    uneven = arrays[name].copy()
    uneven[3, 0] += 0.25
    with pytest.raises(ValueError, match="dt"):
        fleetbed.Plan.from_arrays(s, {**arrays, name: uneven})


def test_check_is_fleetbed_check_json(cli, tmp_path):
    s = fleetbed.generate("antipodal", seed=2, vehicles=4)
    plan = fleetbed.plan(s, planner="straight")
    (tmp_path / "plan.csv").write_text(plan.to_csv())
    (tmp_path / "scenario.yaml").write_text(s.to_yaml())
    out = cli("check", tmp_path / "scenario.yaml", "--plan", tmp_path / "plan.csv", "--json",
              check=False)
    import json
    assert fleetbed.check(s, plan) == json.loads(out.stdout)
    assert out.returncode == (0 if fleetbed.check(s, plan)["valid"] else 4)


def test_planning_releases_the_gil():
    """A Python thread keeps running while the planner works."""
    # A 40-car ring: long enough to plan (about 1 s here) that the counter's ticks tell.
    s = fleetbed.generate("antipodal", seed=1, vehicles=40)
    ticks, stop = [], threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(time.perf_counter())

    thread = threading.Thread(target=count)
    thread.start()
    try:
        t0 = time.perf_counter()
        fleetbed.plan(s)
        t1 = time.perf_counter()
    finally:
        stop.set()
        thread.join()
    assert t1 - t0 > 0.2, "the plan is too quick to tell"
    # Held, the GIL would stop the counter for the whole call (a switch happens only
    # between bytecodes); 50 ms at either end leave room for the last switch before it.
    inside = [t for t in ticks if t0 + 0.05 < t < t1 - 0.05]
    assert len(inside) > 1000
