// placeholder, being written
#include "fleetbed/scenario_loader.h"
namespace fleetbed {
std::string ScenarioError::to_string() const { return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + key + ": " + message; }
ScenarioLoad load_scenario_file(const std::string& path) { ScenarioLoad l; l.error = ScenarioError{path, 0, 0, "", "loader not written yet"}; return l; }
ScenarioLoad load_scenario_text(const std::string&, const std::string& file) { ScenarioLoad l; l.error = ScenarioError{file, 0, 0, "", "loader not written yet"}; return l; }
}
