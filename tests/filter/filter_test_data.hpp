#pragma once
// Shared pieces of the tests/filter tests: Winter's Table A1 and the scipy reference script.
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace kinelab_filter_test {

/// Winter's Table A1 ("Biomechanics and Motor Control of Human Movement"): 106 frames of
/// 2D walking markers, coordinates in cm.
struct WinterTable {
  double fs_hz = 0.0;              ///< 105 / (t_last − t_first): 69.953 Hz (times are rounded to ms)
  std::vector<std::string> names;  ///< "RIB CAGE X", "RIB CAGE Y", ...
  Eigen::MatrixXd xy_cm;           ///< 106 × 16
};

/// Reads the table (two header lines of quoted names, then FRAME TIME and 16 numbers a row).
WinterTable read_winter_table(const std::filesystem::path& file);

/// Runs tests/filter/scipy_reference.py with `args` under /usr/bin/python3; fails the
/// test (throws std::runtime_error) when it does not exit 0. Returns its stdout lines.
std::vector<std::string> run_scipy_reference(const std::vector<std::string>& args);

/// Runs several commands of the script in one Python process (its `batch` command); returns
/// each command's stdout lines, in order.
std::vector<std::vector<std::string>> run_scipy_batch(const std::vector<std::vector<std::string>>& commands);

/// The numbers of a whitespace-separated line (after `skip` leading words).
std::vector<double> numbers_of(const std::string& line, int skip = 0);

/// Writes the columns of `m` as a whitespace table with 17 significant digits.
void write_table(const std::filesystem::path& file, const Eigen::MatrixXd& m);

/// A number with 17 significant digits, for passing to the script.
std::string exact(double v);

}  // namespace kinelab_filter_test
