#include "kinelab/value.hpp"

#include <charconv>
#include <memory>
#include <utility>
#include <variant>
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

struct Value::Impl {
  std::variant<std::monostate, bool, std::int64_t, double, std::string, List, Map> v;
};

Value::Value() = default;
Value::Value(bool b) : impl_(new Impl{b}) {}
Value::Value(std::int64_t i) : impl_(new Impl{i}) {}
Value::Value(int i) : impl_(new Impl{static_cast<std::int64_t>(i)}) {}
Value::Value(double d) : impl_(new Impl{d}) {}
Value::Value(std::string s) : impl_(new Impl{std::move(s)}) {}
Value::Value(const char* s) : impl_(new Impl{std::string(s)}) {}
Value::Value(List l) : impl_(new Impl{std::move(l)}) {}
Value::Value(Map m) : impl_(new Impl{std::move(m)}) {}
Value::Value(const Value& other)
    : line(other.line),
      column(other.column),
      key_line(other.key_line),
      key_column(other.key_column),
      impl_(other.impl_ ? std::make_unique<Impl>(*other.impl_) : nullptr) {}
Value::Value(Value&& other) noexcept = default;
Value& Value::operator=(const Value& other) {
  if (this != &other) *this = Value(other);
  return *this;
}
Value& Value::operator=(Value&& other) noexcept = default;
Value::~Value() = default;

Value::Type Value::type() const { return impl_ ? static_cast<Type>(impl_->v.index()) : Type::null; }

bool Value::as_bool() const {
  if (auto p = std::get_if<bool>(impl_ ? &impl_->v : nullptr)) return *p;
  wrong_type(*this, "a boolean");
}
std::int64_t Value::as_integer() const {
  if (auto p = std::get_if<std::int64_t>(impl_ ? &impl_->v : nullptr)) return *p;
  wrong_type(*this, "an integer");
}
double Value::as_number() const {
  if (auto p = std::get_if<std::int64_t>(impl_ ? &impl_->v : nullptr)) return static_cast<double>(*p);
  if (auto p = std::get_if<double>(impl_ ? &impl_->v : nullptr)) return *p;
  wrong_type(*this, "a number");
}
const std::string& Value::as_string() const {
  if (auto p = std::get_if<std::string>(impl_ ? &impl_->v : nullptr)) return *p;
  wrong_type(*this, "a string");
}
const Value::List& Value::as_list() const {
  if (auto p = std::get_if<List>(impl_ ? &impl_->v : nullptr)) return *p;
  wrong_type(*this, "a list");
}
const Value::Map& Value::as_map() const {
  if (auto p = std::get_if<Map>(impl_ ? &impl_->v : nullptr)) return *p;
  wrong_type(*this, "a map");
}
const Value* Value::find(const std::string& key) const {
  if (auto p = std::get_if<Map>(impl_ ? &impl_->v : nullptr))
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
