// The `antipodal` generator: N vehicles on a circle, each driving to the diametrically
// opposite point, heading through the centre; every start leaveable and every goal
// reachable forward (departure.h, docs/batch.md).
#include "scenario/generator_registry.h"

#include <algorithm>
#include <cmath>

namespace fleetbed::detail {
namespace {

/// The parameters of `antipodal`, with their defaults.
struct AntipodalParams {
  double radius = 0.0;              ///< m; 0 = automatic
  double spacing = 3.0;             ///< m of arc between neighbours (automatic radius)
  double angle_jitter_deg = 3.0;    ///< deg along the circle
  double radius_jitter = 0.3;       ///< m across the circle
  double heading_jitter_deg = 5.0;  ///< deg off the centre
  double margin = 3.0;              ///< m between the circle and the walls
  bool walls = true;                ///< walls around the world
};

template <class V>
void visit_fields(AntipodalParams& p, V&& v) {
  v("radius", p.radius, "m, circle radius; 0 = max(6, N * spacing / (2 pi))");
  v("spacing", p.spacing, "m of arc between neighbours when the radius is automatic");
  v("angle_jitter_deg", p.angle_jitter_deg,
    "deg, each start moves along the circle by up to +/- this");
  v("radius_jitter", p.radius_jitter, "m, each start moves radially by up to +/- this");
  v("heading_jitter_deg", p.heading_jitter_deg,
    "deg, start heading off the centre by up to +/- this");
  v("margin", p.margin, "m between the circle and the walls");
  v("walls", p.walls, "true: walls around the world, false: none");
}

std::optional<std::string> out_of_range(const AntipodalParams& p) {
  return RangeCheck()
      .between("radius", p.radius, 0.0, 1e4)
      .between("spacing", p.spacing, 0.5, 100.0)
      .between("angle_jitter_deg", p.angle_jitter_deg, 0.0, 45.0)
      .between("radius_jitter", p.radius_jitter, 0.0, 10.0)
      .between("heading_jitter_deg", p.heading_jitter_deg, 0.0, 45.0)
      .between("margin", p.margin, 0.5, 100.0)
      .error;
}

GeneratorResult antipodal(const GeneratorRequest& request, int count) {
  AntipodalParams p;
  std::string model = "agv";
  if (auto error = apply_settings("antipodal", request, model, p)) return {std::nullopt, *error};
  const double radius = p.radius > 0.0 ? p.radius : std::max(6.0, count * p.spacing / (2.0 * kPi));
  SeededRandom rng(request.seed);
  Scenario s = empty_scenario("antipodal", request, count, model);
  const double extent =
      radius + p.radius_jitter + s.vehicles.front().model.bounding_radius() + p.margin;
  if (p.walls) s.world.bounds = Bounds{Vec2(-extent, -extent), Vec2(extent, extent)};
  // The whole ring turns by a random phase; each vehicle then jitters around its slot,
  // drawn again (alone) until it can leave its start and reach its goal past the vehicles
  // placed before it.
  const double phase = rng.uniform(0.0, 2.0 * kPi / count);
  LeaveableEnds ends(s.world, s.vehicles.front().model);
  for (int attempt = 0; attempt < kPlacementAttempts; ++attempt) {
    ends.clear();
    bool placed_all = true;
    for (int i = 0; i < count && placed_all; ++i) {
      VehicleSpec& v = s.vehicles[i];
      bool placed = false;
      for (int draw = 0; draw < kPlacementAttempts && !placed; ++draw) {
        const double angle = phase + 2.0 * kPi * i / count +
                             deg_to_rad(rng.uniform(-p.angle_jitter_deg, p.angle_jitter_deg));
        const double r = radius + rng.uniform(-p.radius_jitter, p.radius_jitter);
        const double toward_centre = angle + kPi;
        const double heading =
            toward_centre + deg_to_rad(rng.uniform(-p.heading_jitter_deg, p.heading_jitter_deg));
        v.start = rounded_pose(r * std::cos(angle), r * std::sin(angle), heading);
        v.goal = rounded_pose(-v.start.x, -v.start.y, toward_centre);
        placed = ends.add_vehicle(i, v.start, v.goal, 0.2);
      }
      placed_all = placed;
    }
    if (!placed_all) break;  // a slot with no room in as many draws will not get any
    if (placement_valid(s, 0.2)) return {s, {}};
  }
  return {std::nullopt, "generator antipodal: no valid placement found; give a larger radius"};
}

}  // namespace

GeneratorEntry antipodal_generator() {
  return {"antipodal", 4,
          "N vehicles on a circle, each driving to the opposite point through the centre",
          describe_keys<AntipodalParams>, antipodal};
}

}  // namespace fleetbed::detail
