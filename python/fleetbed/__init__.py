"""fleetbed: a testbed for fleets of car-like vehicles, from Python.

A thin layer over fleetbed's C++ core (the extension ``fleetbed._core``): the same loader,
planners, Box2D execution, plan checker, run folders and batches as the ``fleetbed``
command line, with numpy arrays for plans and traces. docs/python.md describes it.

    import fleetbed
    scenario = fleetbed.generate("antipodal", seed=7, vehicles=4)
    plan = fleetbed.plan(scenario)
    run = fleetbed.run(scenario, plan)
    print(run.report["success"], run.report["collision_count"])

Planning, simulation and batches release the GIL.
"""

import csv
import io
import json
import os
import warnings

import numpy as np

from . import _core
from ._core import Plan, Run, Scenario, ScenarioError, generator_names

__all__ = [
    "Plan",
    "Run",
    "Scenario",
    "ScenarioError",
    "batch",
    "check",
    "generate",
    "generator_names",
    "plan",
    "run",
]

# The command line's overrides, as keyword arguments of plan(), run() and batch().
_OVERRIDES = ("interference", "max_iterations", "vehicle_model", "duration", "set")


def _setting_text(value):
    """A Python value as the text of a YAML value (--set key=value, generator keys)."""
    if isinstance(value, str):
        return value
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    return json.dumps(value, default=_json_default)


def _json_default(value):
    if isinstance(value, (np.generic, np.ndarray)):
        return value.tolist()
    raise TypeError(f"{type(value).__name__} is not a scenario value")


def _assignments(sets):
    """`set` as a list of "key=value": from a dict {key: value} or a list of such strings."""
    if sets is None:
        return []
    if isinstance(sets, dict):
        return [f"{key}={_setting_text(value)}" for key, value in sets.items()]
    if isinstance(sets, str):
        return [sets]
    return [str(s) for s in sets]


def _overridden(scenario, preset, overrides, planner=None):
    """`scenario` with the command line's overrides applied (a copy), or itself without any;
    `planner` is --planner, the scenario's planner.algorithm."""
    unknown = sorted(set(overrides) - set(_OVERRIDES))
    if unknown:
        raise TypeError(
            f"unknown override {', '.join(unknown)} (expected {', '.join(_OVERRIDES)}; "
            'any scenario key through set={"planner.eta": 50})'
        )
    if not isinstance(scenario, Scenario):
        raise TypeError(f"expected a fleetbed.Scenario, got {type(scenario).__name__}")
    if preset is None and planner is None and not any(v is not None for v in overrides.values()):
        return scenario
    max_iterations = overrides.get("max_iterations")
    duration = overrides.get("duration")
    return scenario.with_overrides(
        preset=preset or "",
        interference=overrides.get("interference") or "",
        max_iterations=-1 if max_iterations is None else int(max_iterations),
        vehicle_model=overrides.get("vehicle_model") or "",
        duration=-1.0 if duration is None else float(duration),
        sets=_assignments(overrides.get("set")),
        planner=planner or "",
    )


def _scenario_from_dict(d):
    """Loads a scenario from a dict of the YAML schema (scenarios/README.md).

    The dict is written as JSON text (json.dumps, two-space indent), which the YAML loader
    reads: the checks and messages are the loader's. Raises ScenarioError naming the key;
    its line and column are those of that JSON text, its file "<dict>".
    """
    if not isinstance(d, dict):
        raise TypeError(f"Scenario.from_dict: expected a dict, got {type(d).__name__}")
    text = json.dumps(d, indent=2, ensure_ascii=False, default=_json_default)
    return Scenario.from_yaml(text, "<dict>")


def _scenario_from_file(path, check_placement=True):
    """Loads and validates a scenario file (YAML, scenarios/README.md); raises ScenarioError
    with the file, line, column and key. check_placement=False skips the checks of the
    starts' and goals' placement, as a batch over imported benchmark instances does."""
    return Scenario._from_file(os.fspath(path), bool(check_placement))


Scenario.from_dict = staticmethod(_scenario_from_dict)
Scenario.from_file = staticmethod(_scenario_from_file)


def generate(kind, seed=0, vehicles=None, **params):
    """A seeded scenario of generator `kind` (generator_names()), as `fleetbed generate`.

    `vehicles` None is the generator's default; `params` are its keys (docs/batch.md),
    e.g. generate("antipodal", seed=1, radius=8). The same arguments give the same scenario.
    Raises ScenarioError for an unknown kind or key, or a bad value.
    """
    settings = [(key, _setting_text(value)) for key, value in params.items()]
    return _core._generate(kind, int(seed), -1 if vehicles is None else int(vehicles), settings)


def plan(scenario, preset=None, planner=None, **overrides):
    """Plans every vehicle of `scenario` (as `fleetbed plan`) and returns a Plan.

    planner: "search" (hybrid A*), "search-chomp" (hybrid A*, then CHOMP on it), "chomp"
    (multi-vehicle CHOMP with the scenario's planner settings) or "straight" (the
    baseline); None: the scenario's planner.algorithm (preset default: search, thesis2015:
    chomp). preset, interference, max_iterations, vehicle_model, duration and
    set={key: value} are the command line's overrides. A plan that failed comes back with
    its status (plan.status, plan.message), not as an error.
    """
    return _core._plan(_overridden(scenario, preset, overrides, planner), "")


def _plan_from_arrays(scenario, arrays):
    """A plan made in Python: {vehicle name: array}, every vehicle of `scenario`.

    Each array has one row per waypoint k = 0 ... n + 1, start and goal included, in the
    units of plan.csv: t, x, y, heading and optionally direction (1 forward, -1 reverse, the
    gear of the segment leaving the waypoint), or the six columns of Plan.arrays(). t must
    be k * dt; x, y is the body centre. heading (and curvature) are accepted and not read:
    fleetbed derives both from the positions, as it does reading plan.csv. The plan is read
    by the reader of `fleetbed run --plan` and is checked and executed like any other
    (status "external"). Raises ValueError naming the vehicle.
    """
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(["vehicle", "k", "t", "x", "y", "heading", "curvature", "direction"])
    for name, rows in arrays.items():
        a = np.asarray(rows, dtype=float)
        if a.ndim != 2 or a.shape[1] not in (4, 5, 6) or a.shape[0] < 1:
            raise ValueError(
                f"Plan.from_arrays: {name}: expected rows t, x, y, heading[, direction] "
                f"(or the six columns of Plan.arrays()), got shape {a.shape}"
            )
        bad = np.argwhere(~np.isfinite(a))
        if bad.size:
            k, column = bad[0]
            raise ValueError(f"Plan.from_arrays: {name}: row {k}, column {column} is not finite")
        direction = a[:, -1] if a.shape[1] in (5, 6) else np.ones(a.shape[0])
        for k, row in enumerate(a):
            if direction[k] not in (1.0, -1.0):
                raise ValueError(
                    f"Plan.from_arrays: {name}: row {k}: direction {direction[k]!r} "
                    "(expected 1 or -1)"
                )
            writer.writerow(
                [name, k, repr(row[0]), repr(row[1]), repr(row[2]), repr(row[3]), "0",
                 int(direction[k])]
            )
    return Plan._from_csv(scenario, out.getvalue(), "<arrays>.csv")


Plan.from_arrays = staticmethod(_plan_from_arrays)


def _plan_from_file(scenario, path, step_time=None, retime=False):
    """A plan file read as `fleetbed run --plan FILE [--step-time S] [--retime]` reads it:
    fleetbed's plan.csv (a name ending in .csv) or a CL-CBS solution (YAML; docs/interop.md).

    step_time: s per CL-CBS step (None: the smallest at which no step exceeds the vehicle's
    speed limit); retime: drive each stretch between cusps and waits rest to rest at 0.9
    max_accel. A file that cannot be read raises ScenarioError with the reader's message and
    its file, line, column and key. The plan's status is "external"; checks and runs of it
    allow the file's rounding (plan.coordinate_resolution), as the command line does.
    """
    return Plan._from_file(scenario, os.fspath(path), _step_time(step_time), bool(retime))


Plan.from_file = staticmethod(_plan_from_file)


def _step_time(step_time):
    return 0.0 if step_time is None else float(step_time)


def _is_path(plan):
    return isinstance(plan, (str, os.PathLike))


def _file_options_only(plan, step_time, retime, call):
    if not _is_path(plan) and (step_time is not None or retime):
        raise TypeError(
            f"{call}: step_time and retime apply to a plan file (give its path, or read it "
            "with Plan.from_file(scenario, path, step_time=, retime=))"
        )


def check(scenario, plan, step_time=None, retime=False):
    """The plan checker's verdict on `plan` for `scenario` as a dict, as `fleetbed check
    --json` prints it: valid, vehicles_checked, violation_counts, violations.

    `plan` is a Plan or the path of a plan file, read as `fleetbed check --plan FILE
    [--step-time S] [--retime]` reads it (a vehicle the file lacks is a violation, not an
    error; an unreadable file raises ScenarioError).
    """
    _file_options_only(plan, step_time, retime, "check")
    if _is_path(plan):
        return json.loads(
            _core._check_file(scenario, os.fspath(plan), _step_time(step_time), bool(retime))
        )
    return json.loads(_core._check(scenario, plan))


def run(scenario, plan=None, planner=None, preset=None, step_time=None, retime=False,
        **overrides):
    """Executes a plan in Box2D and measures it, as `fleetbed run`; returns a Run.

    Without `plan` the scenario is planned first with `planner` (as for plan()). A Plan
    made by plan(), read, or built with Plan.from_arrays() is executed as given (an external one as
    `fleetbed run --plan`). A path is a plan file, run as `fleetbed run --plan FILE
    [--step-time S] [--retime]` (step_time and retime as for Plan.from_file()). Overrides as
    for plan(). A run that cannot execute (a failed plan, a point-vehicle scenario) raises
    ValueError (ScenarioError for a plan file that cannot be read); collisions are results.
    """
    _file_options_only(plan, step_time, retime, "run")
    if plan is None:
        return _core._run(_overridden(scenario, preset, overrides, planner), "")
    scenario = _overridden(scenario, preset, overrides)
    if _is_path(plan):
        return _core._run_file(scenario, os.fspath(plan), _step_time(step_time), bool(retime))
    return _core._run_plan(scenario, plan)


def _run_report(self):
    """report.json of the run as a dict (computed once)."""
    cached = self.__dict__.get("_report")
    if cached is None:
        cached = self.__dict__["_report"] = json.loads(self._report_json())
    return cached


def _run_render(self, dir, video=True, frames=False, figures=True, fps=None, size=None):
    """Renders the run into folder `dir` (created if missing), as `fleetbed render`:
    video.mp4, frames/frame_00000.png ..., plan.png, convergence.png, curvature.png.
    fps and size (width, height) default to the scenario's render settings. Returns
    {"status", "message", "frames", "files"}; without ffmpeg the video's frames are
    written as PNG, with a warning (status "no_ffmpeg"). Raises RuntimeError on failure."""
    outcome = self._render(
        os.fspath(dir), bool(video), bool(frames), bool(figures), float(fps or 0.0),
        None if size is None else (int(size[0]), int(size[1])),
    )
    if outcome["status"] == "no_ffmpeg":
        warnings.warn(outcome["message"], RuntimeWarning, stacklevel=2)
    return outcome


def _run_save(self, dir):
    """Writes the run folder `dir` (scenario.yaml, plan.csv, convergence.csv, trace.csv,
    report.json) as `fleetbed run --out dir` does, each file atomically."""
    self._save(os.fspath(dir))


Run.report = property(_run_report)
Run.save = _run_save
Run.success = property(lambda self: self.report["success"], doc="Every vehicle succeeded.")
Run.render = _run_render


# Columns of results.csv that hold a yes/no as 1/0.
_BOOLEAN_COLUMNS = ("success", "plan_valid")


def _cell(column, text):
    if text == "":
        return None
    if column in _BOOLEAN_COLUMNS:
        return text == "1"
    for convert in (int, float):
        try:
            return convert(text)
        except ValueError:
            pass
    return text


def batch(generator=None, count=None, seed=0, scenarios=None, plans=None, step_time=0.0,
          retime=False, jobs=0, out="batch", planner=None, preset=None, interference=None,
          max_iterations=None, set=None, shard="1/1", resume=False, progress=False,
          render_failures=0, gl=None):
    """Plans and executes many scenarios in parallel, as `fleetbed batch` (docs/batch.md).

    Either generator="KIND[:key=value,...]" with count and seed (run i uses seed + i), or
    scenarios: scenario files (loaded without the placement check, as the command does) or
    Scenario objects. plans: a folder of external plans for scenario files (NAME.yaml runs
    PLANS/NAME.yaml or PLANS/NAME.csv), read with step_time and retime as Plan.from_file()
    reads them, all before any run (a bad one raises ScenarioError). Writes batch.json, results.csv, summary.json and summary.png into `out`;
    render_failures=K reruns the first K failed runs into out/failures/run-INDEX/ with a
    video; gl "egl" or "osmesa" is their GL context (None: $FLEETBED_GL, else osmesa). jobs 0
    uses every core; shard "K/N"; resume skips the runs already there (also those of a
    `fleetbed batch` of the same batch). Returns (summary, results): summary.json as a dict
    and one dict per results.csv row (None for an empty cell). Raises RuntimeError when
    summary.png or a failure's render could not be written (the reason is on stderr; the
    other files are written), warns when ffmpeg is missing (the frames are then PNG).
    """
    if (generator is None) == (scenarios is None):
        raise ValueError("batch: give either generator= and count=, or scenarios= (not both)")
    if plans is None and (retime or step_time):
        raise ValueError("batch: step_time and retime apply to plans (a folder of plan files)")
    loaded, ids = [], []
    if scenarios is not None:
        for item in scenarios:
            if isinstance(item, Scenario):
                loaded.append(item)
                ids.append(item.name)
            else:
                path = os.fspath(item)
                loaded.append(Scenario.from_file(path, check_placement=False))
                ids.append(path)
        if plans is not None:
            plans = os.fspath(plans)
            if not os.path.isdir(plans):
                raise ValueError(f"batch: plans {plans}: no such folder")
            if any(isinstance(item, Scenario) for item in scenarios):
                raise ValueError("batch: plans need scenario files (NAME.yaml runs PLANS/NAME.*)")
    elif plans is not None:
        raise ValueError("batch: plans need scenario files")
    out = os.fspath(out)
    summary_text, results_text, status = _core._batch(
        generator or "", int(count or 0), int(seed), loaded, ids, plans or "",
        float(step_time), bool(retime), int(jobs), out, planner or "", preset or "",
        interference or "", -1 if max_iterations is None else int(max_iterations),
        _assignments(set), shard, bool(resume), bool(progress), int(render_failures), gl or "",
    )
    if status == _EXIT_NO_VIDEO:
        warnings.warn(f"batch {out}: ffmpeg is missing: the failed runs' videos were written "
                      "as PNG frames", RuntimeWarning, stacklevel=2)
    elif status != 0:
        raise RuntimeError(f"batch {out}: summary.png or a failed run's render could not be "
                           "written (the reason is on stderr); the batch's other files are")
    reader = csv.DictReader(io.StringIO(results_text))
    results = [{column: _cell(column, text) for column, text in row.items()} for row in reader]
    return json.loads(summary_text), results


# The exit status of `fleetbed batch` when ffmpeg is missing (app/commands.h, kExitNoVideo).
_EXIT_NO_VIDEO = 3
