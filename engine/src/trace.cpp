#include "fleetbed/trace.h"

#include "fleetbed/output.h"

#include <sstream>

namespace fleetbed {

const char* collision_kind_name(CollisionKind kind) {
  switch (kind) {
    case CollisionKind::vehicle_vehicle: return "vehicle-vehicle";
    case CollisionKind::vehicle_obstacle: return "vehicle-obstacle";
    case CollisionKind::vehicle_wall: return "vehicle-wall";
  }
  return "?";
}

std::string trace_csv(const Trace& trace, const std::vector<std::string>& names) {
  std::ostringstream out;
  out << "t,vehicle,x,y,heading,speed,steer,steer_cmd,speed_cmd\n";
  for (const TraceSample& s : trace) {
    out << format_double(s.t) << ',' << names.at(static_cast<size_t>(s.vehicle)) << ',' << format_double(s.x)
        << ',' << format_double(s.y) << ',' << format_double(s.heading) << ',' << format_double(s.speed) << ','
        << format_double(s.steer) << ',' << format_double(s.steer_cmd) << ',' << format_double(s.speed_cmd)
        << '\n';
  }
  return out.str();
}

}  // namespace fleetbed
