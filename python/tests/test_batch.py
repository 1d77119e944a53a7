"""fleetbed.batch(): the rows and summary of `fleetbed batch`."""

import csv
import json
import os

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


SMALL_VIDEO = {"render.width": 160, "render.height": 96, "render.fps": 5}


def png_size(path):
    """(width, height) from a PNG's IHDR chunk."""
    data = open(path, "rb").read(24)
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")


def without_timing(report):
    report = dict(report)
    report.pop("timing")
    report["planner"] = {k: v for k, v in report["planner"].items() if k != "wall_time_s"}
    return report


def test_batch_writes_summary_png_and_renders_failures_as_the_command(cli, tmp_path):
    # Straight lines through the centre: every antipodal run collides, so runs 0 and 1 are
    # the first two failures.
    args = dict(generator="antipodal:vehicles=3", count=3, seed=20, planner="straight")
    summary, results = fleetbed.batch(**args, set=SMALL_VIDEO, render_failures=2,
                                      out=tmp_path / "py")
    sets = [arg for key, value in SMALL_VIDEO.items() for arg in ("--set", f"{key}={value}")]
    cli("batch", "--generator", args["generator"], "--count", 3, "--seed", 20, "--planner",
        "straight", *sets, "--render-failures", 2, "--out", tmp_path / "cli", "--quiet")
    assert [r["success"] for r in results] == [False] * 3
    assert summary["success"]["count"] == 0
    for folder in ("py", "cli"):
        assert png_size(tmp_path / folder / "summary.png") == (1280, 720)
        assert sorted(os.listdir(tmp_path / folder / "failures")) == ["run-00000", "run-00001"]
    for run in ("run-00000", "run-00001"):
        py, ref = tmp_path / "py" / "failures" / run, tmp_path / "cli" / "failures" / run
        assert (py / "video.mp4").stat().st_size > 0
        for name in ("plan.csv", "trace.csv", "scenario.yaml"):
            assert (py / name).read_text() == (ref / name).read_text(), name
        # report.json gained the render's GL context and font, as the command's did.
        py_report, ref_report = (json.loads((d / "report.json").read_text()) for d in (py, ref))
        assert py_report["render"] == ref_report["render"]
        assert without_timing(py_report) == without_timing(ref_report)


def test_batch_refuses_a_failure_video_it_cannot_render_before_any_run(tmp_path):
    with pytest.raises(ValueError, match="render.width"):
        fleetbed.batch(generator="antipodal", count=1, render_failures=1,
                       set={"render.width": 161}, out=tmp_path)
    with pytest.raises(ValueError, match="gl"):
        fleetbed.batch(generator="antipodal", count=1, gl="vulkan", out=tmp_path)
    with pytest.raises(ValueError, match="retime"):
        fleetbed.batch(generator="antipodal", count=1, retime=True, out=tmp_path)
    assert not (tmp_path / "batch.json").exists()


@pytest.fixture
def plans_batch(cli, source_dir, tmp_path):
    """The command-line arguments of a batch of two imported CL-CBS instances with the
    solutions CL-CBS wrote for them, retimed; and the same as fleetbed.batch() keywords."""
    data = os.path.join(source_dir, "tests", "data", "clcbs")
    (tmp_path / "scenarios").mkdir()
    files = []
    for instance in ("map_50by50_obst25_agents5_ex1", "map_50by50_obst25_agents10_ex0"):
        files.append(str(tmp_path / "scenarios" / f"{instance}.yaml"))
        cli("import", "clcbs", os.path.join(data, f"{instance}.yaml"), "-o", files[-1])
    plans = os.path.join(data, "solutions")
    return ([*files, "--plans", plans, "--retime", "--quiet"],
            dict(scenarios=files, plans=plans, retime=True))


def rows_of(path):
    with open(path, newline="") as f:
        return [{k: v for k, v in row.items() if k not in WALL} for row in csv.DictReader(f)]


def interrupt_after_first_row(folder):
    """results.csv as a kill after the first finished run leaves it."""
    lines = (folder / "results.csv").read_text().splitlines(keepends=True)
    assert len(lines) == 3
    (folder / "results.csv").write_text("".join(lines[:2]))


def test_a_plans_batch_resumes_across_python_and_the_command(cli, plans_batch, tmp_path):
    cli_args, py_args = plans_batch
    cli("batch", *cli_args, "--out", tmp_path / "whole")
    whole = rows_of(tmp_path / "whole" / "results.csv")
    assert len(whole) == 2

    # Begun in Python, resumed by the command.
    fleetbed.batch(**py_args, out=tmp_path / "py")
    manifest = json.loads((tmp_path / "py" / "batch.json").read_text())
    assert manifest == json.loads((tmp_path / "whole" / "batch.json").read_text())
    assert manifest["plans"] == {"folder": py_args["plans"], "step_time": 0.0, "retime": True}
    interrupt_after_first_row(tmp_path / "py")
    out = cli("batch", *cli_args, "--out", tmp_path / "py", "--resume")
    assert "1 resumed, 1 executed" in out.stdout
    assert rows_of(tmp_path / "py" / "results.csv") == whole

    # Begun by the command, resumed in Python.
    cli("batch", *cli_args, "--out", tmp_path / "cli")
    interrupt_after_first_row(tmp_path / "cli")
    summary, results = fleetbed.batch(**py_args, out=tmp_path / "cli", resume=True)
    assert rows_of(tmp_path / "cli" / "results.csv") == whole
    assert [fleetbed._cell("success", r["success"]) for r in whole] == [
        r["success"] for r in results]
    assert summary["runs"] == 2 and summary["batch"] == manifest

    # Another retiming is another batch: refused, as the command refuses it.
    with pytest.raises(ValueError, match="describes a different batch"):
        fleetbed.batch(**{**py_args, "retime": False}, out=tmp_path / "cli", resume=True)


def test_a_bad_plan_stops_the_batch_before_any_run_as_the_command(cli, plans_batch, tmp_path):
    cli_args, py_args = plans_batch
    plans = tmp_path / "plans"
    plans.mkdir()
    first, second = py_args["scenarios"]
    solution = os.path.join(py_args["plans"], os.path.basename(second))
    (plans / os.path.basename(second)).write_text(open(solution).read().replace("x:", "x: z #", 1))
    files = [first, second]
    out = cli("batch", *files, "--plans", plans, "--out", tmp_path / "cli", check=False)
    assert out.returncode == 2
    with pytest.raises(fleetbed.ScenarioError) as error:
        fleetbed.batch(scenarios=files, plans=plans, out=tmp_path / "py")
    assert str(error.value) == out.stderr.strip()
    assert error.value.file == str(plans / os.path.basename(second)) and error.value.line
    assert not (tmp_path / "py" / "batch.json").exists()
    # Two plans for one scenario: refused as well.
    (plans / os.path.basename(second)).unlink()
    for ext in (".yaml", ".csv"):
        (plans / (os.path.basename(first)[:-5] + ext)).write_text("")
    with pytest.raises(fleetbed.ScenarioError, match="two plans"):
        fleetbed.batch(scenarios=files, plans=plans, out=tmp_path / "py")
