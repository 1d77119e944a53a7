#pragma once
/// \file run_report.h
/// A run as the record room stores it (fleetbed/record/run_folder.h): the simulator
/// measures, record owns the files. These fill the plain values; report_json() and
/// write_run_folder() turn them into report.json and a run folder.

#include "fleetbed/record/run_folder.h"
#include "fleetbed/scenario/scenario.h"
#include "fleetbed/sim/runner.h"

namespace fleetbed::sim {

/// The measured execution of `run` (DESIGN.md, Measurement): status, collisions,
/// separations, warnings, per-vehicle metrics and the wall-clock profile. Distances that do
/// not exist (one vehicle, no obstacle) and the time to goal of a vehicle that never
/// arrived are left empty.
ExecutionReport execution_report(const RunResult& run);

/// The whole record of a run: the scenario it ran, its plan, trace and execution report.
/// Takes `run` by value: pass it with std::move to keep its trace without a copy.
RunRecord run_record(const Scenario& scenario, RunResult run);

}  // namespace fleetbed::sim
