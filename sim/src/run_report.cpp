#include "fleetbed/sim/run_report.h"

#include <cmath>

namespace fleetbed::sim {

namespace {

nlohmann::json optional_number(const std::optional<double>& value) {
  if (value && std::isfinite(*value)) return *value;
  return nullptr;
}

}  // namespace

nlohmann::json execution_report(const Scenario& scenario, const RunResult& run) {
  (void)scenario;
  nlohmann::json j;
  j["status"] = enum_name(run.status);
  j["message"] = run.message;
  j["success"] = run.success;
  j["simulated_time"] = run.simulated_time;
  j["collision_count"] = run.collisions.size();
  nlohmann::json counts = nlohmann::json::object();
  for (CollisionKind kind : {CollisionKind::vehicle_vehicle, CollisionKind::vehicle_obstacle, CollisionKind::vehicle_wall})
    counts[collision_kind_name(kind)] = run.collision_count(kind);
  j["collision_counts"] = counts;
  nlohmann::json collisions = nlohmann::json::array();
  for (const CollisionEvent& e : run.collisions)
    collisions.push_back({{"t", e.t}, {"a", e.a}, {"b", e.b}, {"kind", collision_kind_name(e.kind)}, {"x", e.x},
                          {"y", e.y}, {"relative_speed", e.relative_speed}});
  j["collisions"] = collisions;
  j["min_vehicle_separation"] = optional_number(run.min_vehicle_separation);
  j["min_obstacle_clearance"] = optional_number(run.min_obstacle_clearance);
  j["warnings"] = {{"total", run.warnings.total()},
                   {"non_finite_state", run.warnings.non_finite_state},
                   {"non_finite_command", run.warnings.non_finite_command}};
  nlohmann::json vehicles = nlohmann::json::array();
  for (const VehicleMetrics& m : run.vehicles) {
    vehicles.push_back({{"name", m.name},
                        {"reached_goal", m.reached_goal},
                        {"time_to_goal", m.reached_goal ? nlohmann::json(m.time_to_goal) : nlohmann::json(nullptr)},
                        {"path_length", m.path_length},
                        {"cross_track_rms", m.cross_track_rms},
                        {"cross_track_max", m.cross_track_max},
                        {"schedule_error_max", m.schedule_error_max},
                        {"plan_violations", m.plan_violations},
                        {"plan_curvature_ratio_max", m.plan_curvature_ratio_max},
                        {"steer_saturation_s", m.steer_saturation_s},
                        {"demanded_curvature_max", m.demanded_curvature_max}});
  }
  j["vehicles"] = vehicles;
  return j;
}

nlohmann::json timing_report(const RunResult& run) {
  const RunProfile& p = run.profile;
  const double sim_wall = p.total_s - p.plan_s;
  return {{"plan_s", p.plan_s},         {"setup_s", p.setup_s},     {"sense_s", p.sense_s},
          {"track_s", p.track_s},       {"record_s", p.record_s},   {"measure_s", p.measure_s},
          {"actuate_s", p.actuate_s},   {"step_s", p.step_s},       {"contacts_s", p.contacts_s},
          {"total_s", p.total_s},       {"steps", p.steps},
          {"real_time_factor", sim_wall > 0.0 ? nlohmann::json(run.simulated_time / sim_wall) : nlohmann::json(nullptr)}};
}

}  // namespace fleetbed::sim
