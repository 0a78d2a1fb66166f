#include "kinelab/io/csv_header.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>

#include "kinelab/error.hpp"

namespace kinelab::io {
namespace {

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

std::vector<std::string> split_cells(const std::string& line, char delimiter) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') cell += line[++i];
      else if (c == '"') quoted = false;
      else cell += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == delimiter) {
      cells.push_back(trimmed(cell));
      cell.clear();
    } else {
      cell += c;
    }
  }
  cells.push_back(trimmed(cell));
  return cells;
}

}  // namespace

std::vector<std::vector<std::string>> read_csv_header(const std::filesystem::path& file, std::size_t rows,
                                                      char delimiter) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw DataError(file.string() + ": cannot read the file");
  std::vector<std::vector<std::string>> out;
  std::string line;
  while (out.size() < rows && std::getline(in, line)) {
    if (out.empty() && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    out.push_back(split_cells(line, delimiter));
  }
  if (out.size() < rows)
    throw DataError(file.string() + ": expected " + std::to_string(rows) + " header line(s), the file has " +
                    std::to_string(out.size()));
  return out;
}

std::optional<std::vector<std::vector<std::string>>> try_read_csv_header(const std::filesystem::path& file,
                                                                        std::size_t rows, char delimiter) {
  try {
    return read_csv_header(file, rows, delimiter);
  } catch (const Error&) {
    return std::nullopt;
  }
}

std::vector<std::string> landmarks_of_header(const std::vector<std::string>& names, const std::string& axes) {
  std::vector<std::string> out;
  for (const auto& n : names) {
    if (n.size() < 3 || n[n.size() - 2] != '_') continue;
    const char axis = static_cast<char>(std::tolower(static_cast<unsigned char>(n.back())));
    const bool is_axis = std::any_of(axes.begin(), axes.end(), [&](char a) {
      return std::tolower(static_cast<unsigned char>(a)) == axis;
    });
    if (!is_axis) continue;
    std::string name = n.substr(0, n.size() - 2);
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(std::move(name));
  }
  return out;
}

}  // namespace kinelab::io
