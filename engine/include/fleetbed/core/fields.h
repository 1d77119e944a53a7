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
#include <cstring>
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

}  // namespace fleetbed
