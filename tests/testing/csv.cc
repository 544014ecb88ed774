#include "testing/csv.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <sstream>

#include "testing/cli.h"

namespace handy::testing {

std::vector<double> NumericCsv::Column(const std::string& name) const {
  std::vector<double> column;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] != name) continue;
    column.reserve(rows.size());
    for (const auto& row : rows) column.push_back(row.at(i));
    return column;
  }
  ADD_FAILURE() << "no column " << name;
  return column;
}

NumericCsv ReadNumericCsv(const std::filesystem::path& file) {
  std::istringstream in(ReadFile(file));
  NumericCsv csv;
  std::string line, cell;
  std::getline(in, line);
  for (std::istringstream h(line); std::getline(h, cell, ',');) csv.header.push_back(cell);
  for (int number = 2; std::getline(in, line); ++number) {
    std::vector<double> row;
    for (std::istringstream r(line); std::getline(r, cell, ',');) {
      std::size_t used = 0;
      double value = 0.0;
      try {
        value = std::stod(cell, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != cell.size() || cell.empty()) {
        ADD_FAILURE() << file << " line " << number << ": '" << cell << "' is not a number";
      }
      row.push_back(value);
    }
    csv.rows.push_back(std::move(row));
  }
  return csv;
}

}  // namespace handy::testing
