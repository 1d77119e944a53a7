#pragma once
/// \file trace.h
/// What an execution produced, as plain data shared by the simulator (which writes it)
/// and the renderer (which draws it): sampled vehicle states and collision events.

#include <cstddef>
#include <string>
#include <vector>

namespace fleetbed {

/// One vehicle's state at one sample time. Position is the body centre (m), heading in
/// rad, speed in m/s (signed, along the heading), steering angles in rad.
struct TraceSample {
  double t = 0.0;
  int vehicle = 0;  ///< index into Scenario::vehicles
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;
  double speed = 0.0;
  double steer = 0.0;
  double steer_cmd = 0.0;
  double speed_cmd = 0.0;
};

/// Who touched whom.
enum class CollisionKind { vehicle_vehicle, vehicle_obstacle, vehicle_wall };

/// The name of a collision kind as written in reports: "vehicle-vehicle", ...
const char* collision_kind_name(CollisionKind kind);

/// A contact that began touching (DESIGN.md, Execution).
struct CollisionEvent {
  double t = 0.0;  ///< s
  CollisionKind kind = CollisionKind::vehicle_vehicle;
  std::string a;   ///< a vehicle's name
  std::string b;   ///< a vehicle's name, "obstacle[i]" or "wall"
  double x = 0.0;  ///< contact point, m
  double y = 0.0;
  double relative_speed = 0.0;  ///< m/s, speed of a relative to b at the point
};

/// Samples in time order, all vehicles of one time together.
using Trace = std::vector<TraceSample>;

/// Reserves room for `samples` samples in `trace`, as std::vector::reserve does, and asks the
/// kernel to back that room with transparent huge pages where it has them: a trace recorded
/// into fresh memory then faults once per 2 MiB instead of once per 4 kB (bench/README.md,
/// "Simulation"). Samples already in `trace` are kept.
void reserve_trace(Trace& trace, std::size_t samples);

/// trace.csv text: `t,vehicle,x,y,heading,speed,steer,steer_cmd,speed_cmd`, with the
/// vehicle's name in the second column.
std::string trace_csv(const Trace& trace, const std::vector<std::string>& vehicle_names);

}  // namespace fleetbed
