#pragma once
/// \file number_text.h
/// Numbers as text, the one convention of every file fleetbed writes (plan.csv, trace.csv,
/// report.json's numbers, scenario.yaml, results.csv): text that reads back as exactly the
/// double it came from.

#include <string>

namespace fleetbed {

/// Formats a double with enough digits to read it back bit-identically: the text of
/// printf's "%.17g" in the C locale.
std::string format_double(double value);

/// Appends format_double(value) to `out`, without a temporary string (trace.csv writes nine
/// numbers per sample).
void append_double(std::string& out, double value);

/// The shortest text that reads back as exactly `value` (integers without exponent: "100").
std::string format_shortest(double value);

}  // namespace fleetbed
