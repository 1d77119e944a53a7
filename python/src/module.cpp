// fleetbed._core: the compiled part of the `fleetbed` Python package (python/fleetbed/
// holds the rest). docs/python.md describes the API.
#include "bindings.h"

PYBIND11_MODULE(_core, m) {
  m.doc() =
      "fleetbed's C++ core: scenarios, planners, Box2D execution, runs and batches. Use it "
      "through the `fleetbed` package (docs/python.md).";
  fleetbed::python::bind_scenario(m);
  fleetbed::python::bind_plan(m);
  fleetbed::python::bind_run(m);
  fleetbed::python::bind_batch(m);
}
