#include "filter_test_data.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "support/test_support.hpp"

namespace kinelab_filter_test {

WinterTable read_winter_table(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot open " + file.string());
  std::string header, units;
  std::getline(in, header);
  std::getline(in, units);
  WinterTable t;
  // Marker names are quoted: 'FRAME' 'TIME' 'RIB CAGE' ... (8 markers, X and Y each).
  std::vector<std::string> markers;
  for (std::size_t p = header.find('\''); p != std::string::npos; p = header.find('\'', p + 1)) {
    const std::size_t q = header.find('\'', p + 1);
    markers.push_back(header.substr(p + 1, q - p - 1));
    p = q;
  }
  for (std::size_t i = 2; i < markers.size(); ++i) {
    t.names.push_back(markers[i] + " X");
    t.names.push_back(markers[i] + " Y");
  }
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    rows.push_back(numbers_of(line));
    if (rows.back().size() != t.names.size() + 2)
      throw std::runtime_error(file.string() + ": a row with " + std::to_string(rows.back().size()) + " numbers");
  }
  t.xy_cm.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(t.names.size()));
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < t.names.size(); ++c)
      t.xy_cm(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = rows[r][c + 2];
  t.fs_hz = static_cast<double>(rows.size() - 1) / (rows.back()[1] - rows.front()[1]);
  return t;
}

std::vector<std::string> run_scipy_reference(const std::vector<std::string>& args) {
  std::vector<std::string> argv{kinelab::test::python(),
                                (kinelab::test::source_dir() / "tests/filter/scipy_reference.py").string()};
  argv.insert(argv.end(), args.begin(), args.end());
  const kinelab::test::CommandResult r = kinelab::test::run(argv);
  if (r.exit_code != 0) throw std::runtime_error("scipy_reference.py failed: " + r.err);
  std::vector<std::string> lines;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  return lines;
}

std::vector<std::vector<std::string>> run_scipy_batch(const std::vector<std::vector<std::string>>& commands) {
  kinelab::test::TempDir tmp;
  std::string text;
  for (const auto& c : commands) {
    for (const auto& word : c) text += word + ' ';
    text += '\n';
  }
  kinelab::test::write_file(tmp / "commands.txt", text);
  std::vector<std::vector<std::string>> outputs(1);
  for (const std::string& line : run_scipy_reference({"batch", (tmp / "commands.txt").string()})) {
    if (line == "---")
      outputs.emplace_back();
    else
      outputs.back().push_back(line);
  }
  outputs.pop_back();  // after the last "---"
  if (outputs.size() != commands.size())
    throw std::runtime_error("scipy_reference.py batch: " + std::to_string(outputs.size()) + " outputs for " +
                             std::to_string(commands.size()) + " commands");
  return outputs;
}

std::vector<double> numbers_of(const std::string& line, int skip) {
  std::istringstream in(line);
  std::string word;
  for (int i = 0; i < skip; ++i) in >> word;
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  return v;
}

std::string exact(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

void write_table(const std::filesystem::path& file, const Eigen::MatrixXd& m) {
  std::ostringstream os;
  os.precision(17);
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) os << (c ? " " : "") << m(r, c);
    os << '\n';
  }
  kinelab::test::write_file(file, os.str());
}

}  // namespace kinelab_filter_test
