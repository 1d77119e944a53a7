"""Generate a scenario, plan it with CHOMP, execute it in Box2D and plot the planned and
driven paths (with matplotlib, when it is installed).

    PYTHONPATH=build/python python3 examples/plan_and_run.py [--no-plot] [--out DIR]
"""

import argparse
import os

import fleetbed

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--no-plot", action="store_true", help="do not plot, even with matplotlib")
parser.add_argument("--out", default="example-run", help="run folder to write")
args = parser.parse_args()

scenario = fleetbed.generate("antipodal", seed=3, vehicles=4)
plan = fleetbed.plan(scenario)
print(f"plan: {plan.status} after {plan.iterations} iterations, {plan.wall_time_s:.2f} s")

run = fleetbed.run(scenario, plan)
report = run.report
print(f"run: success {report['success']}, {report['collision_count']} collisions, "
      f"plan valid {report['plan_check']['valid']}")
run.save(args.out)
print(f"wrote {args.out}/{{report.json,plan.csv,trace.csv,...}}")

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    plt = None
if plt is not None and not args.no_plot:
    trace = run.trace  # a numpy structured array: trace["x"], trace["vehicle"], ...
    fig, ax = plt.subplots(figsize=(7, 6))
    for i, (name, rows) in enumerate(plan.arrays().items()):  # rows t, x, y, heading, ...
        line, = ax.plot(rows[:, 1], rows[:, 2], "--", label=f"{name} planned")
        driven = trace[trace["vehicle"] == i]
        ax.plot(driven["x"], driven["y"], color=line.get_color(), label=f"{name} driven")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"{scenario.name}: planned (dashed) and driven paths")
    ax.legend(fontsize="small", loc="upper left", bbox_to_anchor=(1.02, 1.0))
    figure = os.path.join(args.out, "paths.png")
    fig.savefig(figure, dpi=120, bbox_inches="tight")
    print(f"wrote {figure}")
