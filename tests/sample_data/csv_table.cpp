#include "csv_table.hpp"

#include <charconv>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace kinelab::test {

namespace {

std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

CsvTable CsvTable::read(const std::filesystem::path& file, bool has_header) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open");
  CsvTable table;
  table.file_ = file;
  table.first_data_line_ = has_header ? 2 : 1;
  std::string line;
  std::size_t line_no = 0;
  std::size_t width = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') throw std::runtime_error(file.string() + ": CR line ending");
    std::vector<std::string> cells = split_cells(line);
    if (line_no == 1) {
      width = cells.size();
      if (has_header) {
        table.header_ = std::move(cells);
        continue;
      }
    }
    if (cells.size() != width)
      throw std::runtime_error(file.string() + ":" + std::to_string(line_no) + ": " +
                               std::to_string(cells.size()) + " cells, expected " + std::to_string(width));
    table.rows_.push_back(std::move(cells));
  }
  return table;
}

std::size_t CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == name) return i;
  throw std::runtime_error(file_.string() + ": no column '" + name + "'");
}

double CsvTable::number(std::size_t row, std::size_t col) const {
  const std::string& cell = rows_.at(row).at(col);
  if (cell.empty()) return std::numeric_limits<double>::quiet_NaN();
  double value = 0.0;
  const char* end = cell.data() + cell.size();
  auto [ptr, ec] = std::from_chars(cell.data(), end, value);
  if (ec != std::errc() || ptr != end)
    throw std::runtime_error(file_.string() + ":" + std::to_string(row + first_data_line_) + ": '" + cell + "' is not a number");
  return value;
}

}  // namespace kinelab::test
