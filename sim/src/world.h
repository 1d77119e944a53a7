#pragma once
// Private to fleetbed::sim: building the Box2D world of a run (DESIGN.md, Execution): zero
// gravity, static bodies for the obstacles and the walls, one dynamic rectangle body per
// car. Every fixture carries a BodyTag in its user data so that contacts can name their
// parties.

#include "fleetbed/scenario/scenario.h"

#include <box2d/box2d.h>

#include <cstdint>
#include <memory>

namespace fleetbed::sim {

/// Who owns a fixture.
enum class BodyKind : std::uint8_t { none = 0, vehicle = 1, obstacle = 2, wall = 3 };

/// A fixture's owner: its kind and its index in Scenario::vehicles or World::obstacles.
struct BodyTag {
  BodyKind kind = BodyKind::none;
  int index = 0;
};

/// Packs a tag into the value stored in b2FixtureUserData::pointer, and back.
std::uintptr_t encode_tag(const BodyTag& tag);
BodyTag decode_tag(std::uintptr_t pointer);

/// Thickness of the wall boxes laid outside World::bounds (m).
constexpr double kWallThickness = 1.0;

/// A new world for the scenario: zero gravity, sleeping off, a static body per obstacle
/// (circle, box or convex polygon; polygons of more than 8 points are split into a fan)
/// and a static body of four wall boxes just outside the bounds when there are bounds.
/// No cars: add them with add_car_body(). The caller owns the world. Safe to call from
/// several threads at once (Box2D's lazily filled contact table is filled on first use
/// under a std::call_once); each world must then stay on one thread.
std::unique_ptr<b2World> make_world(const Scenario& scenario);

/// Adds vehicle `index` of the scenario as a dynamic rectangle body (length x width, at its
/// start pose, density from its mass, no restitution). The world owns the body.
b2Body* add_car_body(b2World& world, const VehicleSpec& vehicle, int index);

}  // namespace fleetbed::sim
