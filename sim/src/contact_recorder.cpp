#include "contact_recorder.h"

#include <utility>

namespace fleetbed::sim {

void ContactRecorder::BeginContact(b2Contact* contact) {
  b2Fixture* fa = contact->GetFixtureA();
  b2Fixture* fb = contact->GetFixtureB();
  BegunContact c;
  c.a = decode_tag(fa->GetUserData().pointer);
  c.b = decode_tag(fb->GetUserData().pointer);
  b2WorldManifold manifold;
  contact->GetWorldManifold(&manifold);
  const int32 count = contact->GetManifold()->pointCount;
  if (count > 0) {
    b2Vec2 sum(0.0f, 0.0f);
    for (int32 i = 0; i < count; ++i) sum += manifold.points[i];
    c.point = (1.0f / static_cast<float>(count)) * sum;
  } else {
    c.point = 0.5f * (fa->GetBody()->GetWorldCenter() + fb->GetBody()->GetWorldCenter());
  }
  const b2Vec2 va = fa->GetBody()->GetLinearVelocityFromWorldPoint(c.point);
  const b2Vec2 vb = fb->GetBody()->GetLinearVelocityFromWorldPoint(c.point);
  c.relative_speed = (va - vb).Length();
  buffer_.push_back(c);
}

std::vector<BegunContact> ContactRecorder::take() {
  std::vector<BegunContact> out;
  out.swap(buffer_);
  return out;
}

}  // namespace fleetbed::sim
