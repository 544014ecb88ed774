// A numeric CSV file (the timeseries.csv that `handy run` writes) read as columns by name, for
// tests that assert on what the CLI wrote.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace handy::testing {

/// A CSV file of numbers with a header line.
struct NumericCsv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  /// The column called `name`, top to bottom; a test failure (and an empty vector) if the file
  /// has no such column.
  std::vector<double> Column(const std::string& name) const;
};

/// Reads `file` (the header, then one row of numbers per line). A cell that is not a number
/// fails the calling test with the file, line and cell.
NumericCsv ReadNumericCsv(const std::filesystem::path& file);

}  // namespace handy::testing
