#pragma once
/// \file
/// A parameter value as written in a pipeline config: null, boolean, integer, number,
/// string, list or map, with the line and column it came from.

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <variant>  // not needed here any more; kept for the files that relied on it
#include <vector>

#include "kinelab/sdk_export.hpp"

namespace kinelab {

/// A JSON-like value tree. Maps keep the order of the config file.
class KINELAB_SDK_EXPORT Value {
 public:
  /// What a value holds.
  enum class Type { null = 0, boolean, integer, number, string, list, map };
  using List = std::vector<Value>;
  using Map = std::vector<std::pair<std::string, Value>>;

  /// A null value.
  Value();
  Value(bool b);
  Value(std::int64_t i);
  Value(int i);
  Value(double d);
  Value(std::string s);
  Value(const char* s);
  Value(List l);
  Value(Map m);
  Value(const Value& other);
  /// Takes over `other`'s content; `other` becomes null (its line and column stay).
  Value(Value&& other) noexcept;
  Value& operator=(const Value& other);
  Value& operator=(Value&& other) noexcept;
  ~Value();

  Type type() const;
  bool is_null() const { return type() == Type::null; }
  bool is_bool() const { return type() == Type::boolean; }
  bool is_integer() const { return type() == Type::integer; }
  /// True for integers and numbers.
  bool is_number() const { return type() == Type::integer || type() == Type::number; }
  bool is_string() const { return type() == Type::string; }
  bool is_list() const { return type() == Type::list; }
  bool is_map() const { return type() == Type::map; }

  /// The boolean; throws kinelab::Error when it is not one.
  bool as_bool() const;
  /// The integer; throws when it is not one.
  std::int64_t as_integer() const;
  /// An integer or number as double; throws otherwise.
  double as_number() const;
  /// The string; throws when it is not one.
  const std::string& as_string() const;
  /// The list; throws when it is not one.
  const List& as_list() const;
  /// The map; throws when it is not one.
  const Map& as_map() const;
  /// Map entry by key, or nullptr (also when this is not a map).
  const Value* find(const std::string& key) const;

  /// Compact flow-style text ("[1, 2]", "{a: b}"), for messages and run.json.
  std::string to_text() const;
  /// The type as users see it: "null", "boolean", "integer", "number", "string", "list", "map".
  static const char* type_name(Type t);

  int line = 0;    ///< 1-based line in the config (0: not from a file)
  int column = 0;  ///< 1-based column in the config
  int key_line = 0;    ///< for a map entry's value: 1-based line of its key (0: unknown)
  int key_column = 0;  ///< for a map entry's value: 1-based column of its key

 private:
  struct Impl;                  // the content (a variant of the types above)
  std::unique_ptr<Impl> impl_;  // pimpl; null for a null value
};

}  // namespace kinelab
