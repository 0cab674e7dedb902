// Tests - reading trajectory.csv back into numbers (exact: the writer prints shortest round-trip).
#pragma once

#include <charconv>
#include <sstream>
#include <string>
#include <vector>

namespace flightsim::test {

/// Header line and numeric rows of a CSV text; a field that is not a number becomes NaN (tests check).
struct CsvTable {
  std::string header;
  std::vector<std::vector<double>> rows;
};

inline CsvTable parse_csv(const std::string& text) {
  CsvTable table;
  std::istringstream lines(text);
  std::getline(lines, table.header);
  std::string line;
  while (std::getline(lines, line)) {
    std::vector<double> row;
    std::size_t start = 0;
    while (start <= line.size()) {
      const std::size_t end = std::min(line.find(',', start), line.size());
      double v = std::numeric_limits<double>::quiet_NaN();
      const auto [ptr, error] = std::from_chars(line.data() + start, line.data() + end, v);
      if (error != std::errc() || ptr != line.data() + end) v = std::numeric_limits<double>::quiet_NaN();
      row.push_back(v);
      start = end + 1;
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

}  // namespace flightsim::test
