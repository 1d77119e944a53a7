#pragma once
/// \file fields.h
/// Named, documented fields of the configuration structs. Each struct has a
/// `visit_fields(Struct&, Visitor&&)` that calls the visitor once per scenario key, so the
/// loader, the `--set` overrides and the resolved-scenario writer share one list of keys.
///
/// The visitor is called as `v(key, value, doc)` where `value` is one of: `double&`,
/// `int&`, `bool&`, `std::string&`, `Degrees` (an angle stored in radians whose key ends
/// in `_deg`) or a reference to an enum that has an `EnumTable` specialisation.

#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <utility>

namespace fleetbed {

/// An angle stored in radians and written in degrees (the key ends in `_deg`).
struct Degrees {
  double& radians;
};

/// Specialise for each configuration enum: `static constexpr std::array<std::pair<E,
/// const char*>, N> entries`.
template <class E>
struct EnumTable;

/// The name of an enum value, as written in scenario files.
template <class E>
const char* enum_name(E value) {
  for (const auto& entry : EnumTable<E>::entries)
    if (entry.first == value) return entry.second;
  return "?";
}

/// Parses an enum name; returns false (leaving `out` alone) if the name is unknown.
template <class E>
bool parse_enum(const std::string& name, E& out) {
  for (const auto& entry : EnumTable<E>::entries)
    if (name == entry.second) {
      out = entry.first;
      return true;
    }
  return false;
}

/// The accepted names, joined with '|', for error messages and documentation.
template <class E>
std::string enum_choices() {
  std::string s;
  for (const auto& entry : EnumTable<E>::entries) {
    if (!s.empty()) s += '|';
    s += entry.second;
  }
  return s;
}

/// Sets a visited field from command-line text (`key=value` settings such as the
/// generators'): a number for `double&` (finite), a whole number for `int&` (written
/// either way, 3 or 3.0), `true`/`false` (or 1/0) for `bool&`, any text for
/// `std::string&`. Returns what is wrong with the text (the field is then unchanged), or
/// nullopt.
inline std::optional<std::string> set_field_from_text(double& field, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v))
    return "'" + text + "' is not a finite number";
  field = v;
  return std::nullopt;
}
inline std::optional<std::string> set_field_from_text(int& field, const std::string& text) {
  double v = 0.0;
  if (auto error = set_field_from_text(v, text)) return error;
  if (v != std::floor(v)) return std::string("must be a whole number");
  if (std::abs(v) > 1e9) return std::string("must be between -1e9 and 1e9");
  field = static_cast<int>(v);
  return std::nullopt;
}
inline std::optional<std::string> set_field_from_text(bool& field, const std::string& text) {
  if (text == "true" || text == "1") {
    field = true;
  } else if (text == "false" || text == "0") {
    field = false;
  } else {
    return "'" + text + "' is not true or false";
  }
  return std::nullopt;
}
inline std::optional<std::string> set_field_from_text(std::string& field, const std::string& text) {
  field = text;
  return std::nullopt;
}

}  // namespace fleetbed
