#include "fleetbed/renders/scene_data.h"

#include "fleetbed/renders/colors.h"
#include "fleetbed/scenario/run_params.h"

#include <algorithm>
#include <cmath>

namespace fleetbed::renders {
namespace {

double lerp(double a, double b, double f) { return a + (b - a) * f; }

// Interpolates an angle along the shorter arc.
double lerp_angle(double a, double b, double f) { return wrap_angle(a + wrap_angle(b - a) * f); }

VehicleState state_from_plan(const VehicleScene& v, double t) {
  const Trajectory& plan = *v.plan;
  VehicleState s;
  const Vec2 p = position_at_time(plan, t);
  const Vec2 ahead = position_at_time(plan, t + 0.5 * plan.dt);
  const Vec2 behind = position_at_time(plan, t - 0.5 * plan.dt);
  s.pose = {p.x(), p.y(), v.spec->start.heading};
  const Vec2 d = ahead - behind;
  if (t >= plan.duration())
    s.pose.heading = v.spec->goal.heading;
  else if (d.norm() > 1e-9)
    s.pose.heading = std::atan2(d.y(), d.x());
  return s;
}

}  // namespace

SceneData make_scene_data(const Scenario& scenario, const std::vector<Trajectory>& plan,
                          const Trace& trace, const std::vector<CollisionEvent>& collisions) {
  SceneData scene;
  scene.scenario = &scenario;
  scene.vehicles.resize(scenario.vehicles.size());
  for (size_t i = 0; i < scenario.vehicles.size(); ++i) {
    VehicleScene& v = scene.vehicles[i];
    v.spec = &scenario.vehicles[i];
    v.color = vehicle_color(i);
    const Trajectory* match = nullptr;
    for (const Trajectory& tr : plan)
      if (tr.vehicle == v.spec->name) match = &tr;
    if (match == nullptr && i < plan.size() && plan[i].vehicle.empty()) match = &plan[i];
    if (match != nullptr && !match->points.empty()) {
      v.plan = *match;
      const auto curvature = waypoint_curvatures(*match);
      const double kappa_max = v.spec->model.max_curvature();
      for (size_t k = 0; k < match->points.size(); ++k) {
        v.plan_times.push_back(match->dt * static_cast<double>(k));
        if (std::abs(curvature[k]) > kappa_max) v.violations.push_back(k);
      }
      scene.plan_duration = std::max(scene.plan_duration, match->duration());
    }
  }
  for (const TraceSample& s : trace) {
    if (s.vehicle < 0 || static_cast<size_t>(s.vehicle) >= scene.vehicles.size()) continue;
    scene.vehicles[static_cast<size_t>(s.vehicle)].track.push_back(s);
    scene.end_time = std::max(scene.end_time, s.t);
  }
  for (VehicleScene& v : scene.vehicles)
    std::stable_sort(v.track.begin(), v.track.end(),
                     [](const TraceSample& a, const TraceSample& b) { return a.t < b.t; });
  if (trace.empty()) scene.end_time = scene.plan_duration;
  scene.collisions = collisions;
  std::stable_sort(scene.collisions.begin(), scene.collisions.end(),
                   [](const CollisionEvent& a, const CollisionEvent& b) { return a.t < b.t; });
  return scene;
}

VehicleState vehicle_state_at(const SceneData& scene, size_t index, double t) {
  const VehicleScene& v = scene.vehicles.at(index);
  if (v.track.empty()) {
    if (v.plan) return state_from_plan(v, t);
    return {v.spec->start, 0.0};
  }
  const auto& track = v.track;
  auto after = std::upper_bound(track.begin(), track.end(), t,
                                [](double time, const TraceSample& s) { return time < s.t; });
  const TraceSample& a = after == track.begin() ? *after : *(after - 1);
  const TraceSample& b = after == track.end() ? track.back() : *after;
  double f = 0.0;
  if (b.t > a.t) f = std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0);
  VehicleState s;
  s.pose = {lerp(a.x, b.x, f), lerp(a.y, b.y, f), lerp_angle(a.heading, b.heading, f)};
  s.steer = lerp(a.steer, b.steer, f);
  return s;
}

int frame_count(const SceneData& scene, double fps) {
  if (!(fps > 0.0) || !std::isfinite(fps) || !std::isfinite(scene.end_time)) return 1;
  // Within the limits the count fits an int (1e5 s at 1000 fps); beyond them it is cut.
  const double seconds = std::clamp(scene.end_time, 0.0, limits::kMaxSimDuration);
  return static_cast<int>(std::floor(std::min(seconds * fps, 1e9) + 1e-9)) + 1;
}

}  // namespace fleetbed::renders
