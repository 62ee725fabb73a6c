#pragma once
// Markdown table rows for the benchmark tables, printed as they are measured.
#include <cstdio>
#include <string>
#include <vector>

namespace hardpack::bench {

inline void print_row(const std::vector<std::string>& cells) {
  std::string line = "|";
  for (const std::string& cell : cells) line += " " + cell + " |";
  std::puts(line.c_str());
  std::fflush(stdout);  // rows appear as they are measured
}

inline void print_header(const std::vector<std::string>& cells) {
  print_row(cells);
  std::string rule = "|";
  for (std::size_t k = 0; k < cells.size(); ++k) rule += "---|";
  std::puts(rule.c_str());
}

}  // namespace hardpack::bench
