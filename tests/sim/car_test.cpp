// The car body as a bicycle in Box2D: turning circle, steering and speed limits.
#include "car.h"
#include "world.h"

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include <cfloat>
#include <cmath>
#include <random>
#include <vector>

namespace fleetbed::sim {
namespace {

VehicleSpec spec_at_origin() {
  VehicleSpec v;
  v.name = "car";
  return v;
}

// Algebraic (Kasa) circle fit: x^2 + y^2 + D x + E y + F = 0 in least squares.
double fitted_radius(const std::vector<Vec2>& points, Vec2& centre) {
  Eigen::MatrixXd a(static_cast<Eigen::Index>(points.size()), 3);
  Eigen::VectorXd b(static_cast<Eigen::Index>(points.size()));
  for (size_t i = 0; i < points.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    a(r, 0) = points[i].x();
    a(r, 1) = points[i].y();
    a(r, 2) = 1.0;
    b(r) = -points[i].squaredNorm();
  }
  const Eigen::Vector3d s = a.colPivHouseholderQr().solve(b);
  centre = Vec2(-0.5 * s[0], -0.5 * s[1]);
  return std::sqrt(centre.squaredNorm() - s[2]);
}

TEST(Car, FullLockAtLowSpeedDrivesTheMinimumTurningCircle) {
  for (const char* name : {"agv", "straddle_carrier"}) {
    Scenario scenario;
    VehicleSpec v = spec_at_origin();
    v.model = *named_vehicle_model(name);
    auto world = make_world(scenario);
    b2Body* body = add_car_body(*world, v, 0);
    const VehicleModel& m = v.model;
    const double dt = 0.01;
    double steer = 0.0;
    std::vector<Vec2> rear_axle;
    const double speed = 0.3;
    const double lap = 2 * kPi * m.min_turning_radius() / speed;
    const int steps = static_cast<int>(std::ceil((5.0 + lap) / dt));
    for (int k = 0; k < steps; ++k) {
      steer = steer_toward(steer, m.max_steer, m, dt);
      apply_bicycle_impulses(*body, m, steer, speed, dt);
      world->Step(static_cast<float>(dt), 8, 3);
      if (k * dt > 5.0) {  // steering and speed settled
        const VehicleState s = read_car_state(*body, steer);
        rear_axle.push_back(s.pose.position() -
                            0.5 * m.wheelbase *
                                Vec2(std::cos(s.pose.heading), std::sin(s.pose.heading)));
      }
    }
    Vec2 centre;
    const double radius = fitted_radius(rear_axle, centre);
    const double expected = m.wheelbase / std::tan(m.max_steer);
    EXPECT_NEAR(radius, expected, 0.03 * expected) << name;
    // Every sample lies on that circle, not just on average.
    for (const Vec2& p : rear_axle)
      EXPECT_NEAR((p - centre).norm(), radius, 0.01 * expected) << name;
  }
}

TEST(Car, SteeringFollowsTheCommandWithinRateAndLock) {
  VehicleModel m;
  const double dt = 0.01;
  EXPECT_NEAR(steer_toward(0.0, 1.0, m, dt), m.max_steer_rate * dt, 1e-15);
  EXPECT_NEAR(steer_toward(0.0, -1.0, m, dt), -m.max_steer_rate * dt, 1e-15);
  EXPECT_DOUBLE_EQ(steer_toward(0.1, 0.1001, m, dt), 0.1001);
  EXPECT_DOUBLE_EQ(steer_toward(m.max_steer, 2.0, m, dt), m.max_steer);
  EXPECT_NEAR(speed_toward(0.0, 5.0, m, dt), m.max_accel * dt, 1e-15);
}

TEST(Car, AccelerationLimitAndNoSideSlip) {
  Scenario scenario;
  VehicleSpec v = spec_at_origin();
  v.start.heading = 0.4;
  auto world = make_world(scenario);
  b2Body* body = add_car_body(*world, v, 0);
  const double dt = 0.01;
  for (int k = 0; k < 100; ++k) {  // 1 s at max_accel from rest toward 1.5 m/s
    apply_bicycle_impulses(*body, v.model, 0.0, 1.5, dt);
    world->Step(static_cast<float>(dt), 8, 3);
  }
  const VehicleState s = read_car_state(*body, 0.0);
  EXPECT_NEAR(s.speed, v.model.max_accel * 1.0, 1e-3);
  // Straight wheels: it drove along its heading, no lateral drift.
  const double lateral = -std::sin(0.4) * s.pose.x + std::cos(0.4) * s.pose.y;
  EXPECT_NEAR(lateral, 0.0, 1e-4);
  EXPECT_NEAR(s.pose.heading, 0.4, 1e-5);
}

// The three constraints of eq. CAR-1 hold right after the call, from any velocity the body
// had (contacts can leave it anything): no lateral velocity at the rear axle, none across
// the front wheel, and the rear axle's speed along the heading moved toward the command by
// at most max_accel dt. Checked on the body's velocity with the point-velocity formula
// v + w x r, not with the closed form the code uses.
TEST(Car, AfterTheCallTheBodyMovesAsTheBicycle) {
  Scenario scenario;
  VehicleSpec v = spec_at_origin();
  auto world = make_world(scenario);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double dt = 0.01;
  for (int trial = 0; trial < 200; ++trial) {
    v.start = {5.0 * u(rng), 5.0 * u(rng), 3.1 * u(rng)};
    b2Body* body = add_car_body(*world, v, trial);
    const b2Vec2 v0(static_cast<float>(2.0 * u(rng)), static_cast<float>(2.0 * u(rng)));
    body->SetLinearVelocity(v0);
    body->SetAngularVelocity(static_cast<float>(u(rng)));
    const double steer = 0.95 * v.model.max_steer * u(rng);
    const double command = v.model.max_speed * (0.5 + 0.5 * u(rng));
    const double heading = body->GetAngle();
    const Vec2 f(std::cos(heading), std::sin(heading));
    const Vec2 n(-f.y(), f.x());
    const double rear_speed_before = f.dot(Vec2(v0.x, v0.y));
    apply_bicycle_impulses(*body, v.model, steer, command, dt);
    const Vec2 vc(body->GetLinearVelocity().x, body->GetLinearVelocity().y);
    const double w = body->GetAngularVelocity();
    auto point_velocity = [&](const Vec2& r) {
      return Vec2(vc.x() - w * r.y(), vc.y() + w * r.x());
    };
    const double half = 0.5 * v.model.wheelbase;
    const Vec2 rear = point_velocity(-half * f);
    const Vec2 front = point_velocity(half * f);
    const Vec2 across_front(-std::sin(heading + steer), std::cos(heading + steer));
    EXPECT_NEAR(rear.dot(n), 0.0, 1e-5) << trial;
    EXPECT_NEAR(front.dot(across_front), 0.0, 1e-5) << trial;
    const double expected = speed_toward(rear_speed_before, command, v.model, dt);
    EXPECT_NEAR(rear.dot(f), expected, 1e-5) << trial;
    EXPECT_LE(std::abs(rear.dot(f) - rear_speed_before), v.model.max_accel * dt + 1e-5) << trial;
    world->DestroyBody(body);
  }
}

// The simulation drives with tan(steer) = L kappa whenever the actuator reached the angle the
// tracker demanded (steer == atan(L kappa)), and with std::tan elsewhere: trace.csv depends
// on which (tan(atan(x)) need not round to x).
TEST(Car, SteeringTangentIsLKappaAtTheDemandedAngle) {
  const VehicleModel model;
  TrackerOutput decision;
  decision.curvature_demanded = 0.37;
  decision.steer_demanded = std::atan(model.wheelbase * 0.37);
  EXPECT_EQ(steering_tangent(decision.steer_demanded, decision, model), model.wheelbase * 0.37);
  const double held = decision.steer_demanded - 0.01;  // held back by the rate limit
  EXPECT_EQ(steering_tangent(held, decision, model), std::tan(held));
}

TEST(Car, SignedSpeedTracksAReverseCommandWithinItsLimits) {
  const VehicleModel m;  // agv: 1 m/s^2, 1.5 m/s forward, 0.75 m/s in reverse
  const double dt = 0.01;
  EXPECT_NEAR(speed_toward(0.0, -5.0, m, dt), -m.max_accel * dt, 1e-15);
  EXPECT_EQ(speed_toward(-0.745, -5.0, m, dt), -m.max_reverse_speed);
  EXPECT_EQ(speed_toward(-m.max_reverse_speed, -5.0, m, dt), -m.max_reverse_speed);
  EXPECT_EQ(speed_toward(1.495, 5.0, m, dt), m.max_speed);
  // From forward to reverse through zero, at most max_accel dt per step.
  EXPECT_NEAR(speed_toward(0.005, -1.0, m, dt), 0.005 - m.max_accel * dt, 1e-15);
  VehicleModel no_reverse = m;
  no_reverse.max_reverse_speed = 0.0;
  EXPECT_EQ(speed_toward(0.0, -1.0, no_reverse, dt), 0.0);
}

// Backing at full lock the rear axle drives the circle of radius R = L / tan(delta_max), as
// forward, and the heading turns the other way: w = u tan(delta) / L with u < 0. Tolerance:
// each step Box2D moves the body by dt times its velocity and turns it by theta = w dt, a
// rigid motion that is an exact rotation about a point fixed in the body (so the path is an
// exact circle), offset from the instantaneous centre by theta / 2 times the distance to the
// centre of mass; on the rear axle's radius that is |theta| L / 4 to first order, below
// theta^2 R beyond it. Box2D keeps positions in float: each step's update rounds by at most
// half an ulp, FLT_EPSILON / 2 times the extent 2 R + L, and over N steps at most N times
// that (the rounding errors of a steady turn need not cancel).
TEST(Car, FullLockInReverseDrivesTheMinimumTurningCircleBackwards) {
  for (const char* name : {"agv", "clcbs", "straddle_carrier"}) {
    Scenario scenario;
    VehicleSpec v = spec_at_origin();
    v.model = *named_vehicle_model(name);
    const VehicleModel& m = v.model;
    auto world = make_world(scenario);
    b2Body* body = add_car_body(*world, v, 0);
    const double dt = 0.01;
    const double speed = -0.3;
    const double radius = m.wheelbase / std::tan(m.max_steer);
    const double lap = 2 * kPi * radius / std::abs(speed);
    const int steps = static_cast<int>(std::ceil((1.0 + lap) / dt));
    std::vector<Vec2> rear_axle;
    double min_speed = 0.0;
    for (int k = 0; k < steps; ++k) {
      apply_bicycle_impulses(*body, m, m.max_steer, speed, dt);
      world->Step(static_cast<float>(dt), 8, 3);
      const VehicleState s = read_car_state(*body, m.max_steer);
      min_speed = std::min(min_speed, s.speed);
      if (k * dt > 1.0) {  // at speed after 0.3 s of acceleration
        EXPECT_NEAR(body->GetAngularVelocity(), speed * std::tan(m.max_steer) / m.wheelbase, 1e-5)
            << name;
        rear_axle.push_back(s.pose.position() -
                            0.5 * m.wheelbase *
                                Vec2(std::cos(s.pose.heading), std::sin(s.pose.heading)));
      }
    }
    EXPECT_GE(min_speed, speed - 1e-6) << name;
    const double theta = std::abs(speed) * std::tan(m.max_steer) / m.wheelbase * dt;
    const double rounding = steps * 0.5 * FLT_EPSILON * (2.0 * radius + m.wheelbase);
    const double tolerance = theta * m.wheelbase / 4 + theta * theta * radius + rounding;
    Vec2 centre;
    EXPECT_NEAR(fitted_radius(rear_axle, centre), radius, tolerance) << name;
    for (const Vec2& p : rear_axle) EXPECT_NEAR((p - centre).norm(), radius, tolerance) << name;
    // Steering left and backing, the circle's centre is on the car's left, R from the rear
    // axle's start (-L/2, 0), up to the offset of the rotation's fixed point above:
    // |theta| / 2 times the centre of mass's distance hypot(R, L/2) (doubled for the
    // acceleration at the start).
    const double offset = theta * std::hypot(radius, 0.5 * m.wheelbase) + tolerance;
    EXPECT_NEAR(centre.x(), -0.5 * m.wheelbase, offset) << name;
    EXPECT_NEAR(centre.y(), radius, offset) << name;
  }
}

}  // namespace
}  // namespace fleetbed::sim
