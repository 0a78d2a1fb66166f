// The JSON reader `kinelab batch` reads run.json, summary.json and batch.json back with
// (sdk/src/json_reader.cpp, kinelab/json.hpp): any bytes give a value or a kinelab::Error, never a crash.
#include <kinelab/error.hpp>

#include <kinelab/json.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const kinelab::Value v = kinelab::parse_json(text, "run.json");
    (void)v.to_text();
  } catch (const kinelab::Error&) {
  }
  return 0;
}
