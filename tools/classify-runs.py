#!/usr/bin/env python3
"""Executes saved plans one run at a time and says why each failed run failed.

For every scenario DIR/NAME.yaml with a plan PLANS/NAME.csv (tools/save-search-plans.sh),
runs `fleetbed run NAME.yaml --plan NAME.csv` into OUT/NAME and reads its report.json and
trace.csv. Prints one line per failed run: the vehicles in contact with the executed
cross-track error (the centre's distance to its planned path) and schedule error
(s_plan(t) - s_vehicle) of each up to the contact, and the vehicles that ended at rest off
their goal with their distance; then one summary row (runs, collided, runs with a vehicle
at rest beside its goal, succeeded, vehicles succeeded, median over vehicles of the
cross-track max and RMS).

Usage: tools/classify-runs.py FLEETBED DIR PLANS OUT [--label NAME]
"""
import csv
import json
import math
import os
import statistics
import subprocess
import sys


def read_plan(path):
    """{vehicle: [(t, x, y), ...]} from a plan.csv."""
    plans = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            plans.setdefault(row["vehicle"], []).append(
                (float(row["t"]), float(row["x"]), float(row["y"])))
    return plans


def arc_lengths(points):
    s = [0.0]
    for a, b in zip(points, points[1:]):
        s.append(s[-1] + math.hypot(b[1] - a[1], b[2] - a[2]))
    return s


def project(points, s, x, y, hint, window=400):
    """(distance, arc length, segment) of the closest point of segments hint ... hint+window."""
    best = (float("inf"), 0.0, hint)
    for k in range(hint, min(len(points) - 1, hint + window)):
        ax, ay = points[k][1], points[k][2]
        dx, dy = points[k + 1][1] - ax, points[k + 1][2] - ay
        l2 = dx * dx + dy * dy
        f = 0.0 if l2 == 0 else max(0.0, min(1.0, ((x - ax) * dx + (y - ay) * dy) / l2))
        d = math.hypot(x - ax - f * dx, y - ay - f * dy)
        if d < best[0]:
            best = (d, s[k] + f * (s[k + 1] - s[k]), k)
    if len(points) == 1:
        best = (math.hypot(x - points[0][1], y - points[0][2]), 0.0, 0)
    return best


def plan_arc_at(points, s, t):
    if t <= points[0][0]:
        return 0.0
    if t >= points[-1][0]:
        return s[-1]
    dt = points[1][0] - points[0][0]
    k = int(t / dt)
    f = (t - points[k][0]) / dt
    return s[k] + f * (s[k + 1] - s[k])


def errors_until(trace, plan, vehicle, t_end):
    """Max cross-track and max |schedule error| of a vehicle over trace samples t <= t_end."""
    points = plan[vehicle]
    s = arc_lengths(points)
    hint, e_max, sched_max = 0, 0.0, 0.0
    for t, x, y in trace.get(vehicle, []):
        if t > t_end:
            break
        d, arc, hint = project(points, s, x, y, hint)
        e_max = max(e_max, d)
        sched_max = max(sched_max, abs(plan_arc_at(points, s, t) - arc))
    return e_max, sched_max


def read_trace(path):
    trace = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            trace.setdefault(row["vehicle"], []).append(
                (float(row["t"]), float(row["x"]), float(row["y"])))
    return trace


def main():
    args = sys.argv[1:]
    label = None
    if "--label" in args:
        i = args.index("--label")
        label = args[i + 1]
        del args[i:i + 2]
    if len(args) != 4:
        sys.exit(__doc__)
    fleetbed, scen_dir, plan_dir, out_dir = args
    label = label or os.path.basename(os.path.normpath(scen_dir))
    names = sorted(f[:-5] for f in os.listdir(scen_dir) if f.endswith(".yaml"))
    runs = collided = beside = succeeded = vehicles = vehicles_ok = 0
    xt_max, xt_rms = [], []
    for name in names:
        plan_csv = os.path.join(plan_dir, name + ".csv")
        if not os.path.exists(plan_csv):
            continue
        out = os.path.join(out_dir, name)
        subprocess.run([fleetbed, "run", os.path.join(scen_dir, name + ".yaml"), "--plan",
                        plan_csv, "--out", out], stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL, check=False)
        report = json.load(open(os.path.join(out, "report.json")))
        runs += 1
        tol = report["scenario"]["tracker"]["goal_tolerance"] if "scenario" in report and \
            isinstance(report["scenario"], dict) and "tracker" in report["scenario"] else 0.15
        vs = report["vehicles"]
        vehicles += len(vs)
        vehicles_ok += sum(1 for v in vs if v["succeeded"])
        for v in vs:
            xt_max.append(v["cross_track_max"])
            xt_rms.append(v["cross_track_rms"])
        if report["success"]:
            succeeded += 1
            continue
        why = []
        if report["collisions"]:
            collided += 1
            plan = read_plan(plan_csv)
            trace = read_trace(os.path.join(out, "trace.csv"))
            first = report["collisions"][0]
            parties = [first["a"]] + ([first["b"]] if first["kind"] == "vehicle-vehicle" else [])
            detail = []
            for p in parties:
                e, sched = errors_until(trace, plan, p, first["t"])
                detail.append(f"{p} cross-track max {e:.2f} m, schedule {sched:.2f} m")
            why.append(f"{first['kind']} {first['a']}-{first['b']} at t={first['t']:.1f} s "
                       f"({len(report['collisions'])} events): " + "; ".join(detail))
        rest = [v for v in vs if not v["succeeded"] and v["collisions"] == 0 and v["at_rest"]
                and v["goal_distance"] > tol]
        if rest:
            beside += 1
            why.append("at rest beside goal: " + ", ".join(
                f"{v['name']} {v['goal_distance']:.2f} m" for v in rest))
        others = [v for v in vs if not v["succeeded"] and v["collisions"] == 0 and v not in rest]
        if others:
            why.append("other: " + ", ".join(
                f"{v['name']} {'/'.join(v['failures'])}" for v in others))
        print(f"{name}: " + " | ".join(why))
    med = (lambda xs: statistics.median(xs) if xs else float("nan"))
    print(f"| {label} | {runs} | {collided}/{runs} | {beside}/{runs} | {succeeded}/{runs} | "
          f"{vehicles_ok}/{vehicles} | {med(xt_max):.3f} / {med(xt_rms):.3f} m |")


if __name__ == "__main__":
    main()
