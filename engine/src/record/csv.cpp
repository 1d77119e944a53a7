#include "fleetbed/record/csv.h"

namespace fleetbed {

namespace {

// The first characters a spreadsheet reads as the start of a formula (OWASP, "CSV
// Injection"), and the apostrophe that escapes them, which must itself be escaped so that
// the reader can tell an added apostrophe from one the text had.
bool needs_apostrophe(const std::string& text) {
  return !text.empty() && std::string("=+-@\t'").find(text.front()) != std::string::npos;
}

}  // namespace

std::string csv_cell(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  const bool escaped = needs_apostrophe(text);
  if (!escaped && text.find_first_of(",\"") == std::string::npos) return text;
  std::string out = escaped ? "\"'" : "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

bool split_csv_line(const std::string& line, std::vector<std::string>& cells) {
  cells.assign(1, std::string());
  bool quoted = false;      // inside a quoted cell
  bool was_quoted = false;  // the current cell began with a quote
  const auto end_cell = [&] {
    std::string& cell = cells.back();
    if (was_quoted && !cell.empty() && cell.front() == '\'') cell.erase(0, 1);
  };
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cells.back() += c;
      }
    } else if (c == '"' && cells.back().empty()) {
      quoted = true;
      was_quoted = true;
    } else if (c == ',') {
      end_cell();
      cells.emplace_back();
      was_quoted = false;
    } else {
      cells.back() += c;
    }
  }
  end_cell();
  return !quoted;
}

}  // namespace fleetbed
