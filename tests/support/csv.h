// Reading the platform's CSV outputs (frames.csv and the like) in tests.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace test {

inline std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

// The cell of data row `row` (0: the first after the header) in column `name`.
inline std::string csv_cell(const std::string& csv, size_t row, const std::string& name) {
  std::istringstream in(csv);
  std::string header, line;
  std::getline(in, header);
  const std::vector<std::string> names = split_csv_line(header);
  size_t column = 0;
  while (column < names.size() && names[column] != name) ++column;
  if (column == names.size()) throw std::runtime_error("no column " + name + " in: " + header);
  for (size_t i = 0; i <= row; ++i) {
    if (!std::getline(in, line)) throw std::runtime_error("no row " + std::to_string(row));
  }
  const std::vector<std::string> cells = split_csv_line(line);
  return column < cells.size() ? cells[column] : std::string();
}

// A whole CSV file: the header's column names and the rows' cells.
class CsvTable {
 public:
  explicit CsvTable(const std::string& csv) {
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);
    names_ = split_csv_line(line);
    while (std::getline(in, line)) rows_.push_back(split_csv_line(line));
  }
  size_t rows() const { return rows_.size(); }
  // Row `row`'s cell in column `name` ("" when the row is short).
  std::string cell(size_t row, const std::string& name) const {
    size_t column = 0;
    while (column < names_.size() && names_[column] != name) ++column;
    if (column == names_.size()) throw std::runtime_error("no column " + name);
    const std::vector<std::string>& cells = rows_.at(row);
    return column < cells.size() ? cells[column] : std::string();
  }

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace test
