#include "report/table.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace hublab::cli {

void render_table(std::ostream& out, const TableRows& rows, TableFormat f) {
  if (rows.empty()) return;
  std::vector<std::size_t> width(rows[0].size(), 0);
  for (const auto& r : rows)
    for (std::size_t c = 0; c < r.size() && c < width.size(); ++c) width[c] = std::max(width[c], r[c].size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (std::size_t c = 0; c < rows[i].size(); ++c) {
      if (f == TableFormat::Markdown) out << "| " << rows[i][c] << " ";
      else out << rows[i][c] << std::string(width[c] - rows[i][c].size() + 2, ' ');
    }
    out << (f == TableFormat::Markdown ? "|\n" : "\n");
    if (i == 0 && f == TableFormat::Markdown) {
      for (std::size_t c = 0; c < rows[i].size(); ++c) out << "|---";
      out << "|\n";
    }
  }
}

std::string number_list(const std::vector<double>& v) {
  std::ostringstream s;
  for (std::size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
  return s.str();
}

std::string cell(const char* format, double a, double b) {
  char buf[96];
  std::snprintf(buf, sizeof buf, format, a, b);
  return buf;
}

}  // namespace hublab::cli
