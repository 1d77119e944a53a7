"""The Python call overhead of fleetbed.run() against the C++ call it wraps, in one process.

Times sim::run_scenario() + sim::run_record() on a scenario from C++ with the GIL released
(fleetbed._core._time_cpp_run) and fleetbed.run() on the same scenario from Python, the
two interleaved, and prints the medians and their ratio (bench/README.md, "Python").

    PYTHONPATH=build/python python3 python/bench/overhead.py [SCENARIO] [--repeats N]
"""

import argparse
import os
import platform
import statistics
import time

import fleetbed

here = os.path.dirname(os.path.abspath(__file__))
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("scenario", nargs="?",
                    default=os.path.join(here, "..", "..", "scenarios", "port-terminal.yaml"))
parser.add_argument("--repeats", type=int, default=20)
parser.add_argument("--planner", default="chomp")
args = parser.parse_args()

scenario = fleetbed.Scenario.from_file(args.scenario)
fleetbed.run(scenario, planner=args.planner)  # warm up
cpp, python, report = [], [], []

def time_python():
    t0 = time.perf_counter()
    run = fleetbed.run(scenario, planner=args.planner)
    t1 = time.perf_counter()
    run.report  # report.json as a dict, built on first access
    t2 = time.perf_counter()
    python.append(t1 - t0)
    report.append(t2 - t1)
    # The run is freed here, before the next call, as the C++ loop frees its record: both
    # then start from the same heap (a live trace makes the next run's allocations slower).


for i in range(args.repeats):
    if i % 2 == 0:  # alternate the order, so that neither always follows the other
        cpp.extend(fleetbed._core._time_cpp_run(scenario, args.planner, 1))
        time_python()
    else:
        time_python()
        cpp.extend(fleetbed._core._time_cpp_run(scenario, args.planner, 1))

print(f"{scenario.name}, planner {args.planner}, {args.repeats} interleaved repeats, "
      f"Python {platform.python_version()}")
# The minimum is the least disturbed by other processes; the median says how typical it is.
for label, pick in (("min", min), ("median", statistics.median)):
    c, p, r = pick(cpp), pick(python), pick(report)
    print(f"{label:>6}: C++ run_scenario + run_record {c * 1e3:.2f} ms, fleetbed.run() "
          f"{p * 1e3:.2f} ms, ratio Python / C++ {p / c:.4f} ({(p - c) * 1e3:+.3f} ms); "
          f"first run.report {r * 1e3:.2f} ms")
print("run.trace is a view of the run's samples: no copy")
