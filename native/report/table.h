// Tables as cells, rendered as aligned text (for a terminal) or as Markdown
// (table.md files): every table hublab prints goes through here.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace hublab::cli {

enum class TableFormat { Text, Markdown };

// Rows of cells, the first row the header.
using TableRows = std::vector<std::vector<std::string>>;

void render_table(std::ostream& out, const TableRows& rows, TableFormat format);

// Numbers joined by ", " as a stream prints them ("0.01, 1").
std::string number_list(const std::vector<double>& values);

// printf-style formatting of one or two numbers into a cell ("%.1f +- %.1f").
std::string cell(const char* format, double a, double b = 0.0);

}  // namespace hublab::cli
