#include "world.h"

#include "fleetbed/core/physics_limits.h"

#include <algorithm>
#include <mutex>
#include <vector>

namespace fleetbed::sim {

// The loader checks shapes against the engine's copy of Box2D's limits: it must be this one's.
static_assert(float(physics::kLinearSlop) == b2_linearSlop &&
                  physics::kMaxPolygonVertices == b2_maxPolygonVertices &&
                  float(physics::kPolygonRadius) == b2_polygonRadius &&
                  float(physics::kEpsilon) == b2_epsilon,
              "engine/include/fleetbed/core/physics_limits.h differs from Box2D's b2_common.h");

namespace {

b2Vec2 to_b2(const Vec2& p) { return {static_cast<float>(p.x()), static_cast<float>(p.y())}; }

b2FixtureDef static_fixture(const b2Shape* shape, const BodyTag& tag) {
  b2FixtureDef def;
  def.shape = shape;
  def.friction = 0.5f;
  def.restitution = 0.0f;
  def.userData.pointer = encode_tag(tag);
  return def;
}

// Box2D polygons hold at most b2_maxPolygonVertices points: larger convex polygons become
// a fan of pieces that share their first vertex.
void add_convex_polygon(b2Body& body, const std::vector<Vec2>& ccw, const BodyTag& tag) {
  const int n = static_cast<int>(ccw.size());
  const int per_piece = b2_maxPolygonVertices - 1;  // new vertices per piece besides vertex 0
  for (int first = 1; first + 1 < n; first += per_piece - 1) {
    std::vector<b2Vec2> piece{to_b2(ccw[0])};
    for (int k = first; k < n && static_cast<int>(piece.size()) < b2_maxPolygonVertices; ++k)
      piece.push_back(to_b2(ccw[static_cast<size_t>(k)]));
    b2PolygonShape shape;
    shape.Set(piece.data(), static_cast<int32>(piece.size()));
    const b2FixtureDef def = static_fixture(&shape, tag);
    body.CreateFixture(&def);
    if (first + per_piece - 1 >= n - 1) break;
  }
}

void add_obstacle(b2World& world, const Obstacle& obstacle, int index) {
  b2BodyDef def;
  def.type = b2_staticBody;
  b2Body* body = world.CreateBody(&def);
  const BodyTag tag{BodyKind::obstacle, index};
  if (obstacle.kind == ShapeKind::circle) {
    b2CircleShape shape;
    shape.m_p = to_b2(obstacle.center);
    shape.m_radius = static_cast<float>(obstacle.radius);
    const b2FixtureDef fixture = static_fixture(&shape, tag);
    body->CreateFixture(&fixture);
    return;
  }
  add_convex_polygon(*body, obstacle.vertices, tag);
}

void add_walls(b2World& world, const Bounds& bounds) {
  b2BodyDef def;
  def.type = b2_staticBody;
  b2Body* body = world.CreateBody(&def);
  const BodyTag tag{BodyKind::wall, 0};
  const double t = kWallThickness;
  const Vec2 mid = 0.5 * (bounds.min + bounds.max);
  const double hw =
      0.5 * bounds.width() + t;  // half length of the horizontal walls, corners covered
  const double hh = 0.5 * bounds.height() + t;
  struct Box {
    Vec2 centre;
    double hx, hy;
  };
  const Box boxes[4] = {{{mid.x(), bounds.min.y() - 0.5 * t}, hw, 0.5 * t},
                        {{mid.x(), bounds.max.y() + 0.5 * t}, hw, 0.5 * t},
                        {{bounds.min.x() - 0.5 * t, mid.y()}, 0.5 * t, hh},
                        {{bounds.max.x() + 0.5 * t, mid.y()}, 0.5 * t, hh}};
  for (const Box& b : boxes) {
    b2PolygonShape shape;
    shape.SetAsBox(static_cast<float>(b.hx), static_cast<float>(b.hy), to_b2(b.centre), 0.0f);
    const b2FixtureDef fixture = static_fixture(&shape, tag);
    body->CreateFixture(&fixture);
  }
}

// Box2D 2.4 fills its table of contact functions in the process's first contact, without a
// lock; worlds built on several threads at once would race on it. One contact made here,
// once per process before any world is handed out, fills it.
void fill_box2d_contact_table() {
  static std::once_flag once;
  std::call_once(once, [] {
    b2World world(b2Vec2(0.0f, 0.0f));
    b2CircleShape circle;
    circle.m_radius = 1.0f;
    for (int i = 0; i < 2; ++i) {
      b2BodyDef def;
      def.type = b2_dynamicBody;
      def.position.Set(0.5f * static_cast<float>(i), 0.0f);
      world.CreateBody(&def)->CreateFixture(&circle, 1.0f);
    }
    world.Step(0.01f, 1, 1);
  });
}

}  // namespace

std::uintptr_t encode_tag(const BodyTag& tag) {
  return (static_cast<std::uintptr_t>(tag.kind) << 32) | static_cast<std::uint32_t>(tag.index);
}

BodyTag decode_tag(std::uintptr_t pointer) {
  BodyTag tag;
  tag.kind = static_cast<BodyKind>((pointer >> 32) & 0xff);
  tag.index = static_cast<int>(pointer & 0xffffffffu);
  return tag;
}

std::unique_ptr<b2World> make_world(const Scenario& scenario) {
  fill_box2d_contact_table();
  auto world = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
  // A parked car must still answer to the tracker's impulses and be measured every step.
  world->SetAllowSleeping(false);
  for (size_t i = 0; i < scenario.world.obstacles.size(); ++i)
    add_obstacle(*world, scenario.world.obstacles[i], static_cast<int>(i));
  if (scenario.world.bounds) add_walls(*world, *scenario.world.bounds);
  return world;
}

b2Body* add_car_body(b2World& world, const VehicleSpec& vehicle, int index) {
  const VehicleModel& m = vehicle.model;
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = to_b2(vehicle.start.position());
  def.angle = static_cast<float>(vehicle.start.heading);
  b2Body* body = world.CreateBody(&def);
  b2PolygonShape shape;
  shape.SetAsBox(static_cast<float>(0.5 * m.length), static_cast<float>(0.5 * m.width));
  b2FixtureDef fixture;
  fixture.shape = &shape;
  fixture.density = static_cast<float>(m.mass / (m.length * m.width));
  fixture.friction = 0.3f;
  fixture.restitution = 0.0f;
  fixture.userData.pointer = encode_tag({BodyKind::vehicle, index});
  body->CreateFixture(&fixture);
  return body;
}

}  // namespace fleetbed::sim
