#pragma once
/// \file csv.h
/// The one CSV quoting rule of fleetbed's files (plan.csv, trace.csv, results.csv): how a
/// text cell is written and how a line is split back into cells.

#include <string>
#include <vector>

namespace fleetbed {

/// A text cell as written: line breaks become spaces (a row is always one line); a cell
/// that begins with =, +, -, @ or a tab, which a spreadsheet would read as a formula, gets
/// an apostrophe in front (OWASP's advice; Excel ignores the quotes alone), and so does one
/// that begins with an apostrophe; such a cell and one that holds a comma or a quote is
/// quoted (RFC 4180, a quote doubled). split_csv_line() gives back the text (line breaks
/// aside). Numbers are not passed through it.
std::string csv_cell(std::string text);

/// Splits one line (without its newline) into cells, undoing csv_cell()'s quoting: a
/// quoted cell that begins with an apostrophe loses that one apostrophe.
/// Returns false on a quote left open.
bool split_csv_line(const std::string& line, std::vector<std::string>& cells);

}  // namespace fleetbed
