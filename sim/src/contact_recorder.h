#pragma once
// Contact recording (DESIGN.md, Execution): BeginContact only copies what it needs into a
// buffer; the simulation turns the buffer into collision events after the step. Nothing
// here changes the world.

#include "world.h"

#include <box2d/box2d.h>

#include <vector>

namespace fleetbed::sim {

/// A contact that began touching during a step, as seen inside the callback.
struct BegunContact {
  BodyTag a;
  BodyTag b;
  b2Vec2 point{0.0f, 0.0f};     ///< mean of the manifold's world points
  float relative_speed = 0.0f;  ///< |v_a(point) - v_b(point)|, m/s
};

/// Listens for contacts that begin touching and buffers them.
class ContactRecorder : public b2ContactListener {
 public:
  void BeginContact(b2Contact* contact) override;

  /// The contacts begun since the last take(), in callback order; clears the buffer.
  std::vector<BegunContact> take();

  /// True when no contact began since the last take().
  bool empty() const { return buffer_.empty(); }

 private:
  std::vector<BegunContact> buffer_;
};

}  // namespace fleetbed::sim
