#include "host_test_helpers.hpp"

#include <unistd.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace kinelab::test::host {

std::filesystem::path fixture_dir(const std::string& group) {
  return std::filesystem::path(KINELAB_HOST_FIXTURES) / group;
}

std::filesystem::path fixture_library(const std::string& group, const std::string& name) {
  return fixture_dir(group) / ("kinelab-host_fixture_" + name + ".so");
}

std::vector<std::string> plugin_env(const std::vector<std::filesystem::path>& dirs) {
  std::string value;
  for (const auto& d : dirs) value += (value.empty() ? "" : ":") + d.string();
  return {"KINELAB_PLUGIN_PATH=" + value};
}

namespace {

/// The folder holding the CLI copy; removed when the test process ends.
struct IsolatedCli {
  std::filesystem::path root;
  std::filesystem::path program;
  IsolatedCli() {
    root = std::filesystem::temp_directory_path() / ("kinelab-host-cli-" + std::to_string(::getpid()));
    std::filesystem::create_directories(root / "bin");
    program = root / "bin" / "kinelab";
    // A copy, not a link: the host finds its bundle next to the real file. The copy keeps
    // the build tree's RPATH, so it loads the same libkinelab_sdk.
    std::filesystem::copy_file(KINELAB_CLI, program, std::filesystem::copy_options::overwrite_existing);
  }
  ~IsolatedCli() {
    std::error_code ec;
    std::filesystem::remove_all(root, ec);
  }
};

}  // namespace

const std::filesystem::path& isolated_cli() {
  static const IsolatedCli copy;
  return copy.program;
}

CommandResult cli(const std::vector<std::string>& args, const std::vector<std::string>& env) {
  std::vector<std::string> full{isolated_cli().string()};
  full.insert(full.end(), args.begin(), args.end());
  return run(full, env);
}

CommandResult kinelab_in(const std::filesystem::path& cwd, const std::vector<std::string>& args,
                         const std::vector<std::string>& env) {
  std::vector<std::string> full{"env", "-C", cwd.string(), isolated_cli().string()};
  full.insert(full.end(), args.begin(), args.end());
  return run(full, env);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

bool has_line(const std::string& text, const std::string& line) {
  const auto all = lines_of(text);
  return std::find(all.begin(), all.end(), line) != all.end();
}

std::vector<std::string> error_lines(const std::string& text) {
  std::vector<std::string> out;
  for (const auto& l : lines_of(text))
    if (l.find(": error: ") != std::string::npos) out.push_back(l);
  return out;
}

namespace {

// Prints one "path<TAB>value" line per leaf, the path and string values JSON-encoded so a
// tab or a newline inside cannot break the format (decoded again below).
constexpr const char* kFlatten = R"PY(
import json, sys
def out(path, value): print(json.dumps(path) + "\t" + value)
def walk(prefix, v):
    join = lambda k: prefix + ("." if prefix else "") + k
    if isinstance(v, dict):
        out(join("#"), str(len(v)))
        for k, x in v.items(): walk(join(k), x)
    elif isinstance(v, list):
        out(join("#"), str(len(v)))
        for i, x in enumerate(v): walk(join(str(i)), x)
    elif isinstance(v, bool): out(prefix, "true" if v else "false")
    elif v is None: out(prefix, "null")
    elif isinstance(v, str): out(prefix, json.dumps(v))
    else: out(prefix, repr(v))
walk("", json.load(open(sys.argv[1], encoding="utf-8")))
)PY";

std::string decode_json_string(const std::string& quoted) {
  // Python's json.dumps escapes with \" \\ \n \r \t \uXXXX (ASCII output).
  std::string out;
  for (std::size_t i = 1; i + 1 < quoted.size(); ++i) {
    char c = quoted[i];
    if (c != '\\') {
      out += c;
      continue;
    }
    c = quoted[++i];
    switch (c) {
      case 'n': out += '\n'; break;
      case 'r': out += '\r'; break;
      case 't': out += '\t'; break;
      case 'b': out += '\b'; break;
      case 'f': out += '\f'; break;
      case 'u': {
        unsigned cp = static_cast<unsigned>(std::stoul(quoted.substr(i + 1, 4), nullptr, 16));
        i += 4;
        if (cp >= 0xd800 && cp < 0xdc00 && quoted.compare(i + 1, 2, "\\u") == 0) {  // surrogate pair
          const unsigned lo = static_cast<unsigned>(std::stoul(quoted.substr(i + 3, 4), nullptr, 16));
          cp = 0x10000 + ((cp - 0xd800) << 10) + (lo - 0xdc00);
          i += 6;
        }
        if (cp < 0x80) out += static_cast<char>(cp);
        else if (cp < 0x800) {
          out += static_cast<char>(0xc0 | (cp >> 6));
          out += static_cast<char>(0x80 | (cp & 0x3f));
        } else if (cp < 0x10000) {
          out += static_cast<char>(0xe0 | (cp >> 12));
          out += static_cast<char>(0x80 | ((cp >> 6) & 0x3f));
          out += static_cast<char>(0x80 | (cp & 0x3f));
        } else {
          out += static_cast<char>(0xf0 | (cp >> 18));
          out += static_cast<char>(0x80 | ((cp >> 12) & 0x3f));
          out += static_cast<char>(0x80 | ((cp >> 6) & 0x3f));
          out += static_cast<char>(0x80 | (cp & 0x3f));
        }
        break;
      }
      default: out += c;  // \" \\ \/
    }
  }
  return out;
}

}  // namespace

std::map<std::string, std::string> flatten_json_file(const std::filesystem::path& file) {
  const auto r = run({python(), "-c", kFlatten, file.string()});
  if (r.exit_code != 0) throw std::runtime_error("not valid JSON: " + file.string() + ": " + r.err);
  std::map<std::string, std::string> out;
  for (const auto& line : lines_of(r.out)) {
    // Both are ASCII-only after json.dumps, so the tab separates them unambiguously.
    const auto tab = line.find('\t');
    if (tab == std::string::npos) throw std::runtime_error("unexpected flattener output: " + line);
    std::string value = line.substr(tab + 1);
    if (!value.empty() && value.front() == '"') value = decode_json_string(value);
    out[decode_json_string(line.substr(0, tab))] = value;
  }
  return out;
}

std::map<std::string, std::string> flatten_json_text(const std::string& json) {
  TempDir dir;
  write_file(dir / "x.json", json);
  return flatten_json_file(dir / "x.json");
}

std::string sha256sum(const std::filesystem::path& file) {
  const auto r = run({"sha256sum", "--binary", file.string()});
  if (r.exit_code != 0 || r.out.size() < 64) throw std::runtime_error("sha256sum failed: " + r.err);
  return r.out.substr(0, 64);
}

std::string canonical_text(const std::filesystem::path& path) { return std::filesystem::weakly_canonical(path).string(); }

std::vector<std::string> files_under(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (!e.is_directory()) out.push_back(std::filesystem::relative(e.path(), dir).string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace kinelab::test::host
