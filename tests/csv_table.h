#pragma once
// Test helper: a CSV file with a header row, read as text cells by column name.
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace sb::testing {

/// One row: column name -> cell text ("" when empty).
using CsvRow = std::map<std::string, std::string>;

/// The rows of `path` (empty when the file is missing); throws on a ragged row.
inline std::vector<CsvRow> ReadCsv(const std::string& path) {
  std::ifstream in(path);
  std::vector<CsvRow> rows;
  std::string line;
  auto split = [](const std::string& s) {
    std::vector<std::string> cells;
    std::stringstream ss(s);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    if (!s.empty() && s.back() == ',') cells.emplace_back();
    return cells;
  };
  if (!std::getline(in, line)) return rows;
  const std::vector<std::string> header = split(line);
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    if (cells.size() != header.size()) throw std::runtime_error(path + ": ragged row: " + line);
    CsvRow row;
    for (std::size_t k = 0; k < header.size(); ++k) row[header[k]] = cells[k];
    rows.push_back(std::move(row));
  }
  return rows;
}

/// The cell as a number (throws when empty).
inline double Num(const CsvRow& row, const std::string& column) {
  return std::stod(row.at(column));
}

}  // namespace sb::testing
