#pragma once
/// \file run_params.h
/// Settings of the tracker, the physics simulation and the renderer. Plain data: the
/// engine stores and loads them; `fleetbed::sim` and `fleetbed::renders` act on them.

#include "fleetbed/core/fields.h"

namespace fleetbed {

/// Pure-pursuit tracker settings (DESIGN.md, Tracking).
struct TrackerParams {
  double lookahead = 0.6;        ///< m, l_min: lookahead distance at low speed
  double lookahead_max = 2.0;    ///< m, l_max
  double lookahead_gain = 0.8;   ///< s, k_v: lookahead = clamp(k_v v, l_min, l_max)
  double speed_gain = 1.0;       ///< 1/s, k_s: v_cmd = v_plan + k_s (s_plan - s_vehicle)
  double goal_tolerance = 0.15;  ///< m, the vehicle stops within this distance of its goal
  /// rad, a vehicle at rest at its goal succeeds only with its heading this close to the
  /// goal heading. 0.6 rad = 34.4 deg: pure pursuit cuts the last lookahead of a goal arc
  /// and ends about l_min / R off it, 30.1 deg for the agv at full lock (docs/execution.md,
  /// "What is measured", says why).
  double heading_tolerance = 0.6;
  double goal_decel_fraction =
      0.8;  ///< share of max_accel the tracker plans to brake with for the goal
  double projection_window =
      3.0;  ///< m of path searched ahead of the last projection (monotone progress)
};

/// Physics settings (DESIGN.md, Execution).
struct SimParams {
  double dt = 0.01;               ///< s, fixed physics step (100 Hz)
  double duration = 0.0;          ///< s simulated; 0 = the plan's duration plus 20 s
  int velocity_iterations = 8;    ///< Box2D velocity iterations
  int position_iterations = 3;    ///< Box2D position iterations
  double trace_dt = 0.05;         ///< s between rows of trace.csv
  bool stop_when_arrived = true;  ///< end the run early once every vehicle rests at its goal
};

/// Rendering settings (DESIGN.md, Rendering).
struct RenderParams {
  int width = 1280;      ///< px
  int height = 720;      ///< px
  double fps = 30.0;     ///< frames per simulated second
  double margin = 0.05;  ///< share of the world added around it in the view
};

/// Tolerances of the plan checker (`check:`; fleetbed::check_plan(), docs/interop.md, "Judging
/// a plan"). Used by `fleetbed check`, by every run's `plan_check` and by batches.
struct PlanCheckParams {
  double position_tolerance = 0.01;  ///< m, plan start and end against start and goal
  /// rad, the car's heading at the plan's ends (the direction of its first and last motion,
  /// + pi in reverse) against the start and goal headings
  double heading_tolerance = 0.01;
  double curvature_tolerance = 1e-6;  ///< relative: kappa <= kappa_max (1 + this) passes
  double speed_tolerance = 1e-6;      ///< relative: v <= max_speed (1 + this) passes
  double accel_tolerance = 1e-6;      ///< relative: |a| <= max_accel (1 + this) passes
  double sample_spacing = 0.05;       ///< m, largest motion of a footprint point per sample
  /// m, how far each waypoint may lie from where its planner put it (rounding in the file
  /// it came from): curvature is judged on the gentlest path within this of the waypoints.
  /// A plan file's reader raises it to the file's own precision (docs/interop.md).
  double coordinate_resolution = 0.0;
};

/// Ranges the loader enforces on the sim and render sections, far beyond any sensible run
/// (scenarios/README.md, Limits, says why each).
namespace limits {
inline constexpr double kMinSimDt = 1e-4;          ///< s, a 10 kHz physics step
inline constexpr double kMaxSimDt = 1.0;           ///< s; Box2D moves a body at most 2 m a step
inline constexpr double kMaxSimDuration = 1e5;     ///< s simulated (28 h), also of a plan
inline constexpr double kMaxSimSteps = 1e7;        ///< physics steps of a run: 28 h at 100 Hz
inline constexpr double kMaxTraceSamples = 1e7;    ///< rows of trace.csv, 720 MB in memory
inline constexpr int kMaxSolverIterations = 1000;  ///< Box2D velocity or position iterations
inline constexpr double kMinRenderFps = 0.1;       ///< frames per simulated second
inline constexpr double kMaxRenderFps = 1000.0;    ///< frames per simulated second
inline constexpr int kMinFrameSize = 16;           ///< px, render.width and render.height
inline constexpr int kMaxFrameSize = 8192;         ///< px, render.width and render.height
inline constexpr double kMinSampleSpacing = 1e-3;  ///< m, check.sample_spacing
inline constexpr double kMaxSampleSpacing = 10.0;  ///< m, check.sample_spacing
}  // namespace limits

/// Visits every scenario key of the tracker section (see fields.h).
template <class V>
void visit_fields(TrackerParams& p, V&& v) {
  v("lookahead", p.lookahead, "m, l_min: lookahead distance at low speed");
  v("lookahead_max", p.lookahead_max, "m, l_max: longest lookahead");
  v("lookahead_gain", p.lookahead_gain, "s, k_v: lookahead = clamp(k_v v, l_min, l_max)");
  v("speed_gain", p.speed_gain, "1/s, k_s: schedule-keeping gain");
  v("goal_tolerance", p.goal_tolerance, "m, stop within this distance of the goal");
  v("heading_tolerance", p.heading_tolerance,
    "rad, success needs the heading at rest this close to the goal's");
  v("goal_decel_fraction", p.goal_decel_fraction, "share of max_accel used to brake for the goal");
  v("projection_window", p.projection_window, "m of path searched ahead of the last projection");
}

/// Visits every scenario key of the sim section (see fields.h).
template <class V>
void visit_fields(SimParams& p, V&& v) {
  v("dt", p.dt, "s, fixed physics step");
  v("duration", p.duration, "s simulated; 0 = the plan's duration plus 20 s");
  v("velocity_iterations", p.velocity_iterations, "Box2D velocity iterations");
  v("position_iterations", p.position_iterations, "Box2D position iterations");
  v("trace_dt", p.trace_dt, "s between rows of trace.csv");
  v("stop_when_arrived", p.stop_when_arrived, "end the run once every vehicle rests at its goal");
}

/// Visits every scenario key of the check section (see fields.h).
template <class V>
void visit_fields(PlanCheckParams& p, V&& v) {
  v("position_tolerance", p.position_tolerance, "m, plan ends against the start and goal");
  v("heading_tolerance", p.heading_tolerance,
    "rad, the headings a plan says it starts and ends with against the scenario's");
  v("curvature_tolerance", p.curvature_tolerance, "relative: kappa within kappa_max (1 + this)");
  v("speed_tolerance", p.speed_tolerance, "relative: speed within the gear's limit (1 + this)");
  v("accel_tolerance", p.accel_tolerance, "relative: acceleration within max_accel (1 + this)");
  v("sample_spacing", p.sample_spacing, "m, largest motion of a footprint point per sample");
  v("coordinate_resolution", p.coordinate_resolution,
    "m, rounding of the plan's waypoints (raised to a plan file's precision)");
}

/// Visits every scenario key of the render section (see fields.h).
template <class V>
void visit_fields(RenderParams& p, V&& v) {
  v("width", p.width, "px, frame width");
  v("height", p.height, "px, frame height");
  v("fps", p.fps, "frames per simulated second");
  v("margin", p.margin, "share of the world added around it in the view");
}

}  // namespace fleetbed
