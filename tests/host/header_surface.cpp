#include "header_surface.hpp"

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <regex>
#include <set>

namespace kinelab::test::host {
namespace {

int line_of(const std::string& text, std::size_t pos) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
}

/// Line of the first non-space character at or after `pos`.
int first_line_after(const std::string& text, std::size_t pos) {
  while (pos < text.size() && std::isspace(static_cast<unsigned char>(text[pos]))) ++pos;
  return line_of(text, pos);
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

/// `s` with every <...> (nested) removed: "std::map<a, b<c>> x" -> "std::map x".
std::string without_template_args(const std::string& s) {
  std::string out;
  int depth = 0;
  for (char c : s) {
    if (c == '<') ++depth;
    else if (c == '>' && depth > 0) --depth;
    else if (depth == 0) out.push_back(c);
  }
  return out;
}

/// Index of the '}' matching the '{' at `open` (or text.size()).
std::size_t matching_brace(const std::string& text, std::size_t open) {
  int depth = 0;
  for (std::size_t i = open; i < text.size(); ++i) {
    if (text[i] == '{') ++depth;
    else if (text[i] == '}' && --depth == 0) return i;
  }
  return text.size();
}

bool starts_with_word(const std::string& s, const std::string& word) {
  return s.rfind(word, 0) == 0 && (s.size() == word.size() || !(std::isalnum(static_cast<unsigned char>(s[word.size()])) ||
                                                                s[word.size()] == '_'));
}

/// One statement at the top level of a class body, with the access it is under.
struct Member {
  std::string text;
  std::size_t pos = 0;  ///< where it starts in the stripped text
  bool is_private = false;
};

/// The statements of the class body (open, close): data members, declarations, nested types
/// and functions (bodies skipped), each with its access.
std::vector<Member> members_of(const std::string& text, std::size_t open, std::size_t close, bool default_private) {
  std::vector<Member> out;
  bool is_private = default_private;
  std::string current;
  std::size_t start = open + 1;
  auto finish = [&](std::size_t next) {
    const std::string t = trim(current);
    if (!t.empty()) out.push_back({t, start, is_private});
    current.clear();
    start = next;
  };
  for (std::size_t i = open + 1; i < close; ++i) {
    const char c = text[i];
    if (c == ':' && text[i + 1] != ':' && text[i - 1] != ':') {
      const std::string label = trim(current);
      if (label == "public" || label == "private" || label == "protected") {
        is_private = label != "public";
        current.clear();
        start = i + 1;
        continue;
      }
    }
    if (c == ';') {
      finish(i + 1);
      continue;
    }
    if (c == '{') {
      const std::string head = trim(current);
      const bool nested_type = starts_with_word(head, "struct") || starts_with_word(head, "class") ||
                               starts_with_word(head, "union") || starts_with_word(head, "enum") ||
                               head.find("struct ") != std::string::npos;
      const std::string plain = without_template_args(head);
      const auto paren = plain.find('(');
      const auto assign = plain.find('=');
      const bool function = paren != std::string::npos && (assign == std::string::npos || paren < assign);
      const std::size_t end = matching_brace(text, i);
      if (function) {  // a function body: the member ends with it
        current += " {}";
        i = end;
        finish(i + 1);
        continue;
      }
      // A nested type's body (scanned on its own) or a brace initialiser: keep going to ';'.
      current += nested_type ? " {}" : text.substr(i, end - i + 1);
      i = end;
      continue;
    }
    current.push_back(c);
  }
  finish(close);
  return out;
}

/// The names of the types the class body declares ("struct Impl;", "class Values;").
std::set<std::string> nested_declared_types(const std::vector<Member>& members) {
  static const std::regex decl(R"(^(?:struct|class)\s+(\w+)\s*(?:\{\})?$)");
  std::set<std::string> out;
  for (const auto& m : members) {
    std::smatch s;
    if (std::regex_match(m.text, s, decl)) out.insert(s[1].str());
  }
  return out;
}

/// True when the statement declares data (not a function, type, alias, friend or static).
bool is_data_member(const std::string& member) {
  for (const char* word : {"friend", "using", "typedef", "static", "struct", "class", "enum", "union", "template",
                           "static_assert"})
    if (starts_with_word(member, word)) return false;
  if (member.find("operator") != std::string::npos) return false;
  const std::string plain = without_template_args(member);
  const auto paren = plain.find('(');
  const auto assign = plain.find_first_of("={");
  if (paren != std::string::npos && (assign == std::string::npos || paren < assign)) return false;  // a function
  return true;
}

/// The declared name of a data member ("std::vector<double> t_, y_" -> "t_, y_").
std::string member_names(const std::string& member) {
  std::string s = without_template_args(member);
  s = trim(s.substr(0, s.find_first_of("={")));
  const auto last_space = s.find_last_of(" *&");
  std::string name = trim(last_space == std::string::npos ? s : s.substr(last_space + 1));
  // "double a, b" -> the whole declarator list after the type.
  if (s.find(',') != std::string::npos) {
    const auto first = s.find(',');
    const auto before = s.find_last_of(" *&", first);
    name = trim(s.substr(before + 1));
  }
  return name;
}

/// True for `std::unique_ptr<Impl> x`, `std::shared_ptr<const Impl> x` or `Impl* x` with
/// Impl a type the class itself declares (an incomplete nested type: a pimpl).
bool is_pimpl_pointer(const std::string& member, const std::set<std::string>& nested) {
  static const std::regex smart(R"(^(?:std::)?(?:unique_ptr|shared_ptr)\s*<\s*(?:const\s+)?(\w+)\s*>\s*\w+$)");
  static const std::regex raw(R"(^(?:const\s+)?(\w+)\s*\*\s*(?:const\s+)?\w+$)");
  std::smatch m;
  const std::string t = trim(member.substr(0, member.find_first_of("={")));
  if (std::regex_match(t, m, smart) || std::regex_match(t, m, raw)) return nested.count(m[1].str()) != 0;
  return false;
}

/// Findings for private data members of every class and struct in `code` (stripped).
void check_classes(const std::string& name, const std::string& code, std::vector<std::string>& out) {
  static const std::regex head(R"(\b(class|struct)\s+(?:\w+_EXPORT\s+)?(\w+)\s*(?:final\s*)?(?::[^;{]*)?\{)");
  for (auto it = std::sregex_iterator(code.begin(), code.end(), head); it != std::sregex_iterator(); ++it) {
    const auto pos = static_cast<std::size_t>(it->position(0));
    // Not `enum class X {`, nor a template parameter (`<class T>`) or an elaborated type.
    std::size_t b = pos;
    while (b > 0 && std::isspace(static_cast<unsigned char>(code[b - 1]))) --b;
    if (b > 0 && (code[b - 1] == '<' || code[b - 1] == ',' || code[b - 1] == '(')) continue;
    if (b >= 4 && code.compare(b - 4, 4, "enum") == 0) continue;
    const std::size_t open = pos + static_cast<std::size_t>(it->length(0)) - 1;
    const std::size_t close = matching_brace(code, open);
    const bool default_private = (*it)[1].str() == "class";
    const auto members = members_of(code, open, close, default_private);
    const auto nested = nested_declared_types(members);
    int pimpls = 0;
    for (const auto& m : members) {
      if (!m.is_private || !is_data_member(m.text)) continue;
      if (is_pimpl_pointer(m.text, nested) && ++pimpls == 1) continue;
      out.push_back(name + ":" + std::to_string(first_line_after(code, m.pos)) + ": " +
                    (*it)[1].str() + " " + (*it)[2].str() + " has private data member '" + member_names(m.text) +
                    "' (a public class may keep only one pimpl pointer private)");
    }
  }
}

}  // namespace

std::string strip_comments_and_literals(const std::string& text) {
  std::string out = text;
  enum class State { code, line_comment, block_comment, string, character } state = State::code;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const char c = text[i], next = i + 1 < text.size() ? text[i + 1] : '\0';
    switch (state) {
      case State::code:
        if (c == '/' && next == '/') state = State::line_comment, out[i] = ' ';
        else if (c == '/' && next == '*') state = State::block_comment, out[i] = out[i + 1] = ' ', ++i;
        else if (c == '"') state = State::string;
        else if (c == '\'' && !(i > 0 && std::isxdigit(static_cast<unsigned char>(text[i - 1])))) state = State::character;
        break;
      case State::line_comment:
        if (c == '\n') state = State::code;
        else out[i] = ' ';
        break;
      case State::block_comment:
        if (c == '*' && next == '/') state = State::code, out[i] = out[i + 1] = ' ', ++i;
        else if (c != '\n') out[i] = ' ';
        break;
      case State::string:
      case State::character:
        if (c == '\\') out[i] = ' ', out[i + 1] = ' ', ++i;
        else if ((state == State::string && c == '"') || (state == State::character && c == '\'')) state = State::code;
        else if (c != '\n') out[i] = ' ';
        break;
    }
  }
  return out;
}

std::vector<std::string> header_surface_findings(const std::string& name, const std::string& text) {
  const std::string code = strip_comments_and_literals(text);
  std::vector<std::string> out;
  auto each = [&](const std::string& where, const std::regex& re, const std::string& what) {
    for (auto it = std::sregex_iterator(where.begin(), where.end(), re); it != std::sregex_iterator(); ++it)
      out.push_back(name + ":" + std::to_string(first_line_after(where, static_cast<std::size_t>(it->position(0)))) +
                    ": " + what + " '" + it->str() + "'");
  };
  each(code, std::regex(R"(\b\w*[Aa]llocator\w*\b)"), "allocator type");
  each(code, std::regex(R"(\b(?:secure_)?getenv\b)"), "reads the environment:");
  each(code, std::regex(R"(\b\w*[Kk]ernel\w*(?=\s*\())"), "kernel switch");
  // An environment variable that picks a kernel, even if only documented in a comment.
  each(text, std::regex(R"(\bKINELAB_\w*KERNEL\w*\b)"), "kernel switch (environment variable)");
  each(code, std::regex(R"(\bresize_for_overwrite\b)"), "uninitialised resize");
  check_classes(name, code, out);
  return out;
}

}  // namespace kinelab::test::host
