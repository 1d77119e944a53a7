"""Plan files from Python: Plan.from_file(), run() and check() of a plan file with
step_time and retime, as `fleetbed run --plan` and `fleetbed check --plan` read them."""

import json
import os

import fleetbed
import pytest

INSTANCE = "map_50by50_obst25_agents5_ex1"


@pytest.fixture
def clcbs(cli, source_dir, tmp_path):
    """(scenario path, solution path): the CL-CBS instance imported by `fleetbed import
    clcbs`, and the solution CL-CBS wrote for it (tests/data/clcbs)."""
    data = os.path.join(source_dir, "tests", "data", "clcbs")
    scenario = tmp_path / "scenarios" / f"{INSTANCE}.yaml"
    scenario.parent.mkdir()
    cli("import", "clcbs", os.path.join(data, f"{INSTANCE}.yaml"), "-o", scenario)
    return str(scenario), os.path.join(data, "solutions", f"{INSTANCE}.yaml")


def without_timing(report):
    """report.json without what varies between two runs: wall times."""
    report = dict(report)
    report.pop("timing")
    report["planner"] = {k: v for k, v in report["planner"].items() if k != "wall_time_s"}
    return report


@pytest.mark.parametrize("options", [[], ["--retime"], ["--step-time", "2"]])
def test_from_file_reads_as_fleetbed_run_plan(cli, clcbs, tmp_path, options):
    scenario_file, solution = clcbs
    s = fleetbed.Scenario.from_file(scenario_file)
    retime = "--retime" in options
    step_time = 2.0 if "--step-time" in options else None
    plan = fleetbed.Plan.from_file(s, solution, step_time=step_time, retime=retime)
    assert plan.status == "external" and plan.planner == "external"
    cli("run", scenario_file, "--plan", solution, *options, "--out", tmp_path / "cli")
    assert plan.to_csv() == (tmp_path / "cli" / "plan.csv").read_text()
    # Retimed, waypoints are 0.1 s apart; with step_time, one per CL-CBS step of it.
    dt = [rows[1, 0] - rows[0, 0] for rows in plan.arrays().values()]
    if retime:
        assert dt == pytest.approx([0.1] * 5)
    elif step_time:
        assert dt == [2.0] * 5
    # Six significant digits in the file: its rounding is allowed to the checker.
    assert 0 < plan.coordinate_resolution < 1e-3

    # A run of the Plan and a run of the file are `fleetbed run --plan` (bit for bit but
    # wall times), scenario.yaml with the raised check.coordinate_resolution.
    cli_report = json.loads((tmp_path / "cli" / "report.json").read_text())
    by_plan = fleetbed.run(s, plan)
    by_file = fleetbed.run(s, solution, step_time=step_time, retime=retime)
    for run, name in ((by_plan, "py-plan"), (by_file, "py-file")):
        assert without_timing(run.report) == without_timing(cli_report)
        run.save(tmp_path / name)
        for file in ("plan.csv", "trace.csv", "scenario.yaml"):
            assert (tmp_path / name / file).read_text() == (tmp_path / "cli" / file).read_text()
    assert by_file.scenario.to_dict()["check"]["coordinate_resolution"] == pytest.approx(
        plan.coordinate_resolution)


def test_check_of_a_plan_file_is_fleetbed_check(cli, clcbs):
    scenario_file, solution = clcbs
    s = fleetbed.Scenario.from_file(scenario_file)
    verdicts = {}
    for retime in (False, True):
        options = ["--retime"] if retime else []
        expected = json.loads(
            cli("check", scenario_file, "--plan", solution, "--json", *options, check=False).stdout
        )
        verdicts[retime] = fleetbed.check(s, solution, retime=retime)
        assert verdicts[retime] == expected
        assert fleetbed.check(s, fleetbed.Plan.from_file(s, solution, retime=retime)) == expected
    # Retimed, no stretch accelerates beyond 0.9 max_accel (docs/interop.md); as CL-CBS
    # times it, every car starts at full speed.
    assert verdicts[False]["violation_counts"].get("acceleration", 0) > 0
    assert verdicts[True]["violation_counts"].get("acceleration", 0) == 0


def test_step_time_and_retime_need_a_file(clcbs):
    s = fleetbed.Scenario.from_file(clcbs[0])
    plan = fleetbed.Plan.from_file(s, clcbs[1])
    with pytest.raises(TypeError, match="plan file"):
        fleetbed.run(s, plan, retime=True)
    with pytest.raises(TypeError, match="plan file"):
        fleetbed.check(s, plan, step_time=1.0)


def test_a_bad_plan_file_raises_as_the_command_line_says(cli, clcbs, tmp_path):
    scenario_file, solution = clcbs
    s = fleetbed.Scenario.from_file(scenario_file)
    lines = open(solution).read().splitlines()
    number = next(i for i, line in enumerate(lines) if "x:" in line)
    lines[number] = lines[number].replace("x:", "x: not-a-number #", 1)
    bad = tmp_path / "bad.yaml"
    bad.write_text("\n".join(lines) + "\n")
    message = cli("run", scenario_file, "--plan", bad, check=False).stderr.strip()
    for call in (lambda: fleetbed.Plan.from_file(s, bad), lambda: fleetbed.run(s, bad),
                 lambda: fleetbed.check(s, bad)):
        with pytest.raises(fleetbed.ScenarioError) as error:
            call()
        assert str(error.value) == message
        assert error.value.file == str(bad)
        assert error.value.line == number + 1  # 1-based
        assert error.value.column is not None and error.value.key
        assert message.endswith(error.value.message)

    with pytest.raises(fleetbed.ScenarioError) as error:
        fleetbed.Plan.from_file(s, tmp_path / "none.yaml")
    assert error.value.file == str(tmp_path / "none.yaml") and error.value.line is None
    assert error.value.message == "no such plan file"

    # plan.csv carries its own times: retiming one is refused, as by the command line.
    csv = tmp_path / "plan.csv"
    original = fleetbed.Plan.from_file(s, solution)
    csv.write_text(original.to_csv())
    again = fleetbed.Plan.from_file(s, csv)
    assert again.coordinate_resolution == 0  # plan.csv round-trips doubles
    for name, rows in original.arrays().items():  # t, x, y, heading and direction exactly
        assert (again.arrays()[name][:, [0, 1, 2, 3, 5]] == rows[:, [0, 1, 2, 3, 5]]).all()
    message = cli("run", scenario_file, "--plan", csv, "--retime", check=False).stderr.strip()
    with pytest.raises(fleetbed.ScenarioError) as error:
        fleetbed.Plan.from_file(s, csv, retime=True)
    assert str(error.value) == message and error.value.file == str(csv)


def test_plan_arrays_the_reader_refuses_raise_with_the_line_of_the_row():
    s = fleetbed.generate("antipodal", seed=1, vehicles=2)
    arrays = fleetbed.plan(s, planner="straight").arrays()
    late = {name: rows.copy() for name, rows in arrays.items()}
    late["agv2"][3, 0] += 0.01  # t of waypoint 3 no longer k * dt
    with pytest.raises(fleetbed.ScenarioError) as error:
        fleetbed.Plan.from_arrays(s, late)
    # The header is line 1, agv1's rows follow, then agv2's from k = 0.
    assert error.value.file == "<arrays>.csv"
    assert error.value.line == 1 + len(arrays["agv1"]) + 3 + 1
    assert error.value.key == "t" and "waypoint 3 of agv2" in error.value.message
    with pytest.raises(fleetbed.ScenarioError, match="no plan for vehicle 'agv2'"):
        fleetbed.Plan.from_arrays(s, {"agv1": arrays["agv1"]})
