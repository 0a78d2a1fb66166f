#pragma once
/// \file
/// A small streaming JSON writer (run.json, `kinelab plugins --json`, describe --json).

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace kinelab::host {

/// Writes pretty-printed JSON into a string. Calls must nest properly:
/// `begin_object(); key("a"); value(1); end_object();`.
class JsonWriter {
 public:
  void begin_object();
  void end_object();
  void begin_array();
  void end_array();
  void key(std::string_view k);
  void value(std::string_view s);
  void value(const char* s) { value(std::string_view(s)); }
  void value(const std::string& s) { value(std::string_view(s)); }
  void value(double d);
  void value(std::int64_t i);
  void value(int i) { value(static_cast<std::int64_t>(i)); }
  void value(std::size_t i) { value(static_cast<std::int64_t>(i)); }
  void value(bool b);
  void null();
  /// The text written so far (complete once every begin has its end).
  const std::string& str() const { return out_; }
  /// `s` quoted and escaped as a JSON string.
  static std::string quote(std::string_view s);

 private:
  void before_value();
  void newline();
  std::string out_;
  std::vector<bool> first_;  // per open container: nothing written in it yet
  bool after_key_ = false;
};

}  // namespace kinelab::host
