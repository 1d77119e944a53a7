#pragma once
/// \file scene_data.h
/// What a run's pictures are made of, prepared once per run from plain data: the
/// scenario, the planned trajectories, the trace and the collisions. Frames then only
/// look things up in it (DESIGN.md, Rendering: build the picture's data first, then draw).

#include "fleetbed/core/trajectory.h"
#include "fleetbed/record/trace.h"
#include "fleetbed/renders/picture.h"
#include "fleetbed/scenario/scenario.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace fleetbed::renders {

/// A vehicle's drawn state at one moment: body centre (m), heading and steering (rad).
struct VehicleState {
  Pose pose;
  double steer = 0.0;
};

/// One vehicle's share of the scene.
struct VehicleScene {
  const VehicleSpec* spec = nullptr;  ///< points into SceneData::scenario
  Color color;
  std::optional<Trajectory> plan;       ///< its planned trajectory, if there is one
  std::vector<double> plan_times;       ///< s, time of each waypoint
  std::vector<std::size_t> violations;  ///< waypoints with |Menger curvature| > max_curvature()
  std::vector<TraceSample> track;       ///< its trace samples in time order
};

/// Everything the frames and the plan figure of one run need. Holds a reference to the
/// scenario, which must outlive it; the rest is copied.
struct SceneData {
  const Scenario* scenario = nullptr;
  std::vector<VehicleScene> vehicles;      ///< in the scenario's order
  std::vector<CollisionEvent> collisions;  ///< in time order
  double plan_duration = 0.0;              ///< s, the longest plan: the time colour map's end
  double end_time = 0.0;  ///< s, last trace sample (the plan's end without a trace)
};

/// Builds the scene of a run. Plans are matched to vehicles by name, else by position;
/// trace samples by their vehicle index (out-of-range indices are dropped).
SceneData make_scene_data(const Scenario& scenario, const std::vector<Trajectory>& plan,
                          const Trace& trace, const std::vector<CollisionEvent>& collisions);

/// The state of vehicle `index` at time `t` (s): interpolated linearly between the two
/// trace samples around t (heading and steering along the shorter arc), held at the first
/// and last sample outside them. Without a trace: following its plan, else at its start.
VehicleState vehicle_state_at(const SceneData& scene, std::size_t index, double t);

/// Number of frames of a video at `fps` over [0, scene.end_time]: frame i is at t = i / fps.
/// An end time beyond limits::kMaxSimDuration counts as that limit (no run lasts longer).
int frame_count(const SceneData& scene, double fps);

}  // namespace fleetbed::renders
