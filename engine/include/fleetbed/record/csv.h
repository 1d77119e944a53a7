#pragma once
/// \file csv.h
/// The one CSV quoting rule of fleetbed's files (plan.csv, trace.csv, results.csv): how a
/// text cell is written and how a line is split back into cells.

#include <string>
#include <vector>

namespace fleetbed {

/// A text cell as written: line breaks become spaces (a row is always one line); the cell
/// is quoted (RFC 4180, a quote doubled) when it holds a comma or a quote, or begins with
/// =, +, - or @, which a spreadsheet would otherwise read as a formula. split_csv_line()
/// gives back the text (line breaks aside). Numbers are not passed through it.
std::string csv_cell(std::string text);

/// Splits one line (without its newline) into cells, undoing csv_cell()'s quoting.
/// Returns false on a quote left open.
bool split_csv_line(const std::string& line, std::vector<std::string>& cells);

}  // namespace fleetbed
