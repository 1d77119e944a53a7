// `fleetbed keys`: prints every scenario key with its default and meaning, as the
// Markdown tables of scenarios/README.md (a test keeps that file in step with this);
// `fleetbed keys --generators`: the generators' keys, as docs/batch.md lists them.
#include "commands.h"

#include "fleetbed/record/output.h"
#include "fleetbed/scenario/generators.h"
#include "fleetbed/scenario/scenario.h"

#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <type_traits>

namespace fleetbed::app {
namespace {

std::string shortest(double v) { return format_shortest(v); }

/// "cubic|chomp" as "`cubic`, `chomp`" (a bar would split a Markdown table cell).
std::string choices_text(const std::string& choices) {
  std::string out = "`";
  for (char c : choices) out += c == '|' ? std::string("`, `") : std::string(1, c);
  return out + "`";
}

/// The value of a field as text, and its type.
struct FieldText {
  std::string value;
  std::string type;
};

template <class T>
FieldText field_text(T& value) {
  if constexpr (std::is_same_v<std::decay_t<T>, Degrees>) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g",
                  rad_to_deg(value.radians));  // 60, not 59.99999999999999
    return {buf, "number (deg)"};
  } else if constexpr (std::is_enum_v<std::decay_t<T>>)
    return {enum_name(value), choices_text(enum_choices<std::decay_t<T>>())};
  else if constexpr (std::is_same_v<std::decay_t<T>, bool>)
    return {value ? "true" : "false", "bool"};
  else if constexpr (std::is_same_v<std::decay_t<T>, int>)
    return {std::to_string(value), "integer"};
  else if constexpr (std::is_same_v<std::decay_t<T>, double>)
    return {shortest(value), "number"};
  else
    return {value, "string"};
}

/// One table: a key column, a type column, one default column per instance, the meaning.
template <class Params>
void table(std::ostream& out, const std::vector<std::pair<std::string, Params>>& columns) {
  out << "| key | type |";
  for (const auto& c : columns) out << ' ' << c.first << " |";
  out << " meaning |\n|---|---|";
  for (size_t i = 0; i < columns.size(); ++i) out << "---|";
  out << "---|\n";
  std::vector<std::vector<FieldText>> values(columns.size());
  std::vector<std::pair<std::string, std::string>> keys;
  for (size_t i = 0; i < columns.size(); ++i) {
    Params p = columns[i].second;
    visit_fields(p, [&](const char* key, auto&& value, const char* doc) {
      values[i].push_back(field_text(value));
      if (i == 0) keys.emplace_back(key, doc);
    });
  }
  for (size_t k = 0; k < keys.size(); ++k) {
    out << "| `" << keys[k].first << "` | " << values[0][k].type << " |";
    for (size_t i = 0; i < columns.size(); ++i) out << " " << values[i][k].value << " |";
    out << ' ' << keys[k].second << " |\n";
  }
}

}  // namespace

std::string scenario_keys_markdown() {
  std::ostringstream out;
  out << "### `planner:`\n\n";
  out << "`preset` (default `default`) is applied first; the other keys then override it.\n\n";
  table<PlannerParams>(out, {{"default", *planner_preset("default")},
                             {"thesis2015", *planner_preset("thesis2015")}});
  out << "\n### `tracker:`\n\n";
  table<TrackerParams>(out, {{"default", TrackerParams{}}});
  out << "\n### `sim:`\n\n";
  table<SimParams>(out, {{"default", SimParams{}}});
  out << "\n### `render:`\n\n";
  table<RenderParams>(out, {{"default", RenderParams{}}});
  out << "\n### `check:`\n\n";
  table<PlanCheckParams>(out, {{"default", PlanCheckParams{}}});
  out << "\n### Vehicle models (`model:`)\n\n";
  out << "An inline model starts from `base` (default `agv`) and overrides the keys it gives; it "
         "may also set "
         "`name` (default `custom`) and `point` (true: planned as a point, no turning limit, "
         "cannot be driven).\n\n";
  std::vector<std::pair<std::string, VehicleModel>> models;
  for (const auto& name : named_vehicle_model_names())
    models.emplace_back("`" + name + "`", *named_vehicle_model(name));
  table<VehicleModel>(out, models);
  return out.str();
}

std::string generator_keys_markdown() {
  std::ostringstream out;
  for (const std::string& kind : generator_names()) {
    if (out.tellp() > 0) out << '\n';
    out << "### `" << kind << "` (default " << generator_default_vehicles(kind) << " vehicles)\n\n"
        << generator_description(kind) << ".\n\n| key | default | meaning |\n|---|---|---|\n";
    for (const GeneratorKey& k : generator_keys(kind))
      out << "| `" << k.key << "` | " << k.default_value << " | " << k.doc << " |\n";
  }
  return out.str();
}

void add_keys_command(CLI::App& app, CommandFn& selected) {
  CLI::App* sub =
      app.add_subcommand("keys", "print every scenario key with its defaults (Markdown)");
  auto generators = std::make_shared<bool>(false);
  sub->add_flag("--generators", *generators,
                "print the generators' keys (fleetbed generate) instead");
  sub->callback([&selected, generators] {
    selected = [generators] {
      std::cout << (*generators ? generator_keys_markdown() : scenario_keys_markdown());
      return kExitOk;
    };
  });
}

}  // namespace fleetbed::app
