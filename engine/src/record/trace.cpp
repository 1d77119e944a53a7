#include "fleetbed/record/trace.h"

#include "fleetbed/record/csv.h"
#include "fleetbed/record/output.h"
#include "record/huge_pages.h"

#include <string>

namespace fleetbed {

const char* collision_kind_name(CollisionKind kind) {
  switch (kind) {
    case CollisionKind::vehicle_vehicle:
      return "vehicle-vehicle";
    case CollisionKind::vehicle_obstacle:
      return "vehicle-obstacle";
    case CollisionKind::vehicle_wall:
      return "vehicle-wall";
  }
  return "?";
}

void reserve_trace(Trace& trace, std::size_t samples) {
  trace.reserve(samples);
  advise_huge_pages(trace.data(), trace.capacity() * sizeof(TraceSample));
}

std::string trace_csv(const Trace& trace, const std::vector<std::string>& names) {
  std::string out = "t,vehicle,x,y,heading,speed,steer,steer_cmd,speed_cmd\n";
  out.reserve(out.size() + trace.size() * 180);   // about 9 numbers of up to 24 characters a row
  advise_huge_pages(out.data(), out.capacity());  // written once, front to back
  std::vector<std::string> cells;
  for (const std::string& name : names) cells.push_back(csv_cell(name));
  for (const TraceSample& s : trace) {
    append_double(out, s.t);
    out += ',';
    out += cells.at(static_cast<size_t>(s.vehicle));
    for (double v : {s.x, s.y, s.heading, s.speed, s.steer, s.steer_cmd, s.speed_cmd}) {
      out += ',';
      append_double(out, v);
    }
    out += '\n';
  }
  return out;
}

}  // namespace fleetbed
