#include "kinelab/value.hpp"

#include <charconv>
#include <cmath>
#include <string_view>
#include <sstream>

#include "kinelab/error.hpp"

namespace kinelab {
namespace {

[[noreturn]] void wrong_type(const Value& v, const char* wanted) {
  throw Error(std::string("expected ") + wanted + ", got " + Value::type_name(v.type()) + " " +
              v.to_text());
}

void write_text(std::ostringstream& out, const Value& v) {
  switch (v.type()) {
    case Value::Type::null: out << "null"; break;
    case Value::Type::boolean: out << (v.as_bool() ? "true" : "false"); break;
    case Value::Type::integer: out << v.as_integer(); break;
    case Value::Type::number: {
      // Shortest text that reads back as the same double (0.3, not 0.29999999999999999).
      char buf[32];
      auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v.as_number());
      const std::string_view text(buf, static_cast<std::size_t>(end - buf));
      out << text;
      // A whole number keeps a decimal point so it reads as a number, not an integer.
      if (ec == std::errc() && text.find_first_of(".eEn") == std::string_view::npos) out << ".0";
      break;
    }
    case Value::Type::string: out << v.as_string(); break;
    case Value::Type::list: {
      out << '[';
      bool first = true;
      for (const auto& e : v.as_list()) {
        if (!first) out << ", ";
        first = false;
        write_text(out, e);
      }
      out << ']';
      break;
    }
    case Value::Type::map: {
      out << '{';
      bool first = true;
      for (const auto& [k, e] : v.as_map()) {
        if (!first) out << ", ";
        first = false;
        out << k << ": ";
        write_text(out, e);
      }
      out << '}';
      break;
    }
  }
}

}  // namespace

bool Value::as_bool() const {
  if (auto p = std::get_if<bool>(&v_)) return *p;
  wrong_type(*this, "a boolean");
}
std::int64_t Value::as_integer() const {
  if (auto p = std::get_if<std::int64_t>(&v_)) return *p;
  wrong_type(*this, "an integer");
}
double Value::as_number() const {
  if (auto p = std::get_if<std::int64_t>(&v_)) return static_cast<double>(*p);
  if (auto p = std::get_if<double>(&v_)) return *p;
  wrong_type(*this, "a number");
}
const std::string& Value::as_string() const {
  if (auto p = std::get_if<std::string>(&v_)) return *p;
  wrong_type(*this, "a string");
}
const Value::List& Value::as_list() const {
  if (auto p = std::get_if<List>(&v_)) return *p;
  wrong_type(*this, "a list");
}
const Value::Map& Value::as_map() const {
  if (auto p = std::get_if<Map>(&v_)) return *p;
  wrong_type(*this, "a map");
}
const Value* Value::find(const std::string& key) const {
  if (auto p = std::get_if<Map>(&v_))
    for (const auto& [k, v] : *p)
      if (k == key) return &v;
  return nullptr;
}

std::string Value::to_text() const {
  std::ostringstream out;
  write_text(out, *this);
  return out.str();
}

const char* Value::type_name(Type t) {
  switch (t) {
    case Type::null: return "null";
    case Type::boolean: return "boolean";
    case Type::integer: return "integer";
    case Type::number: return "number";
    case Type::string: return "string";
    case Type::list: return "list";
    case Type::map: return "map";
  }
  return "?";
}

}  // namespace kinelab
