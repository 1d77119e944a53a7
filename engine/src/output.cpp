#include "fleetbed/output.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

namespace fleetbed {

void write_file_atomic(const std::string& path, const std::string& contents) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp + ": " + std::strerror(errno));
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw std::runtime_error("cannot write " + tmp + ": " + std::strerror(errno));
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot rename " + tmp + " to " + path + ": " + why);
  }
}

std::string format_double(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  return buf;
}

std::string format_shortest(double value) {
  char buf[40];
  if (std::isfinite(value) && value == std::floor(value) && std::abs(value) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.0f", value);
    return buf;
  }
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, value);
    if (std::strtod(buf, nullptr) == value) break;
  }
  return buf;
}

std::string plan_csv(const Scenario& scenario, const PlanResult& plan) {
  std::ostringstream out;
  out << "vehicle,k,t,x,y,heading,curvature\n";
  for (size_t r = 0; r < plan.trajectories.size(); ++r) {
    const Trajectory& tr = plan.trajectories[r];
    const VehicleSpec& v = scenario.vehicles[r];
    const auto headings = waypoint_headings(tr, v.start.heading, v.goal.heading);
    const auto curvatures = waypoint_curvatures(tr);
    for (size_t k = 0; k < tr.points.size(); ++k) {
      out << tr.vehicle << ',' << k << ',' << format_double(tr.dt * static_cast<double>(k)) << ','
          << format_double(tr.points[k].x()) << ',' << format_double(tr.points[k].y()) << ','
          << format_double(headings[k]) << ',' << format_double(curvatures[k]) << '\n';
    }
  }
  return out.str();
}

std::string convergence_csv(const PlanResult& plan) {
  std::ostringstream out;
  out << "iteration,grad_norm,cost_total,cost_smooth,cost_obstacle,cost_interference,cost_curvature,cost_speed\n";
  for (const IterationRecord& r : plan.history) {
    out << r.iteration << ',' << format_double(r.grad_norm) << ',' << format_double(r.cost_total) << ','
        << format_double(r.cost_smooth) << ',' << format_double(r.cost_obstacle) << ','
        << format_double(r.cost_interference) << ',' << format_double(r.cost_curvature) << ','
        << format_double(r.cost_speed) << '\n';
  }
  return out.str();
}

}  // namespace fleetbed
