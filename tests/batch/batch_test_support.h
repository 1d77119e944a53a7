#pragma once
// What the batch tests share: their folders under the build tree, whole files read and
// written, a small fast batch and its options, the path of the fleetbed program.

#include "fleetbed/scenario/generators.h"
#include "fleetbed/sim/batch.h"

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

namespace fleetbed::test {

/// BUILD/test-output/AREA/PID/NAME, removed if it was there, its parent made: the batch
/// creates it. The process id keeps test processes that CTest runs in parallel (one per
/// test case, each with its own fixture set-up) out of each other's folders.
inline std::string fresh_batch_dir(const std::string& area, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(FLEETBED_BINARY_DIR) / "test-output" /
                                    area / std::to_string(::getpid()) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir.parent_path());
  return dir.string();
}

/// The bytes of the file at `path` ("" when it cannot be read).
inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Replaces the file at `path` by `text`.
inline void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

/// A small, fast batch of `count` runs: two-vehicle antipodal scenarios driven by the
/// straight baseline, run i with seed first_seed + i; its manifest names `test` and the seed.
inline sim::BatchSpec antipodal_spec(long count, std::uint64_t first_seed,
                                     const std::string& test) {
  sim::BatchSpec spec;
  spec.count = count;
  spec.planner = sim::PlannerChoice::straight;
  spec.manifest = {{"test", test}, {"seed", first_seed}};
  spec.make_run = [first_seed](long index) {
    GeneratorRequest request;
    request.kind = "antipodal";
    request.vehicles = 2;
    request.seed = first_seed + static_cast<std::uint64_t>(index);
    GeneratorResult g = generate_scenario(request);
    sim::RunInput input;
    input.seed = request.seed;
    input.scenario_id = g.ok() ? g.scenario->name : "antipodal";
    input.scenario = std::move(g.scenario);
    input.error = g.error;
    return input;
  };
  return spec;
}

/// Options of a batch into `dir` with `jobs` workers and no progress on stderr.
inline sim::BatchOptions options_for(const std::string& dir, int jobs = 1) {
  sim::BatchOptions o;
  o.out_dir = dir;
  o.jobs = jobs;
  o.progress = false;
  return o;
}

/// The fleetbed program of this build.
inline std::string fleetbed_program() { return std::string(FLEETBED_BINARY_DIR) + "/app/fleetbed"; }

}  // namespace fleetbed::test
