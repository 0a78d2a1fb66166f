// The CSV table reader (sdk/src/io/csv_table.cpp). The first byte picks the options: header
// rows 1-4, column 0 kept as text or not, ',' or ';', 1 or 2 threads.
#include <stdexcept>

#include <kinelab/io/csv_table.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t mode = data[0];
  kinelab::io::CsvReadOptions options;
  options.header_rows = 1 + (mode & 3u);
  if (mode & 4u) options.text_columns = {0};
  if (mode & 8u) options.delimiter = ';';
  options.threads = (mode & 16u) ? 2 : 1;
  try {
    const auto table = kinelab::io::parse_csv(kinelab_fuzz::as_text(data + 1, size - 1), "fuzz.csv", options);
    volatile double sum = 0;
    for (double v : table.values()) sum = sum + v;
    for (std::size_t r = 0; r < table.rows; ++r) (void)table.where(r);
    if (!table.names().empty()) (void)table.column(table.names().front());
  } catch (const std::runtime_error&) {
  }
  return 0;
}
