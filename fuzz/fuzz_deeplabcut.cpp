// input.deeplabcut's reader (plugins/input/deeplabcut/deeplabcut_reader.cpp), in the order the
// stage uses it: count the header rows, check the frame index, parse, read.
#include <stdexcept>

#include <kinelab/io/csv_table.hpp>

#include "deeplabcut_reader.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t mode = data[0];
  const std::string text(kinelab_fuzz::as_text(data + 1, size - 1));
  try {
    kinelab::io::CsvReadOptions csv;
    csv.header_rows = kinelab_deeplabcut::count_header_rows(text, "fuzz.csv");
    kinelab_deeplabcut::check_frame_index(text, csv.header_rows, "fuzz.csv");
    const auto table = kinelab::io::parse_csv(text, "fuzz.csv", csv);
    kinelab_deeplabcut::ReadOptions options;
    options.camera = "left";
    options.fps = 50;
    options.min_likelihood = (mode & 1u) ? 0.0 : 0.6;
    if (mode & 2u) options.individual = "mouse1";
    kinelab_deeplabcut::ReadReport report;
    (void)kinelab_deeplabcut::read_deeplabcut(table, options, report);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
