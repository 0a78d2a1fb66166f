// kinelab-manifest LIBRARY: writes LIBRARY's manifest (kinelab-foo.so ->
// kinelab-foo.manifest.json, beside it), so the host can list and check the plugin without
// loading its code. kinelab_add_plugin() runs it after every build of a plugin and again on
// the installed file. It loads the library the way the host does, reads the ABI record
// first and calls the factory only when the record matches this SDK.
//
// A library the host will refuse (no record, another ABI, no factory, a throwing
// constructor) still gets a manifest, without a declaration and with the problem: the host
// then loads that library itself and reports the refusal as before. The tool warns and
// exits 0, so deliberately broken test plugins build; it exits 1 only when it cannot read
// the library file or write the manifest, 2 on a usage error.
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include <boost/dll/shared_library.hpp>

#include <kinelab/plugin.hpp>

#include "kinelab_tools/sha256.hpp"
#include "manifest_json.hpp"

namespace {

namespace fs = std::filesystem;
using kinelab::tools::ManifestContents;

// kinelab-foo.so -> kinelab-foo.manifest.json (the host uses the same rule).
fs::path manifest_path_for(const fs::path& library) {
  return library.parent_path() / (library.stem().string() + ".manifest.json");
}

// Fills m.abi and m.problem; returns the plugin when its declaration can be read. The
// plugin's deleter keeps the library loaded while the declaration is in use.
std::shared_ptr<const kinelab::Plugin> read_library(const fs::path& file, ManifestContents& m) {
  auto lib = std::make_shared<boost::dll::shared_library>();
  boost::dll::fs::error_code ec;
  lib->load(file, ec, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  if (ec) {
    m.problem = "cannot load the library: " + ec.message();
    return nullptr;
  }
  if (!lib->has("kinelab_abi")) {
    m.problem = "no kinelab_abi record";
    return nullptr;
  }
  const auto& raw = lib->get<const kinelab::AbiRecord>("kinelab_abi");
  if (raw.magic != kinelab::kAbiMagic) {
    m.problem = "its kinelab_abi record has a wrong magic number";
    return nullptr;
  }
  kinelab::AbiRecord record{};
  std::memcpy(&record, &raw, std::min<std::size_t>(sizeof record, raw.record_size));
  m.abi = record;
  if (auto why = kinelab::abi_mismatch(record, kinelab::current_abi_record())) {
    m.problem = *why;  // its code is not called
    return nullptr;
  }
  if (!lib->has("kinelab_create_plugin")) {
    m.problem = "no kinelab_create_plugin factory";
    return nullptr;
  }
  try {
    auto& factory = lib->get_alias<kinelab::PluginFactory>("kinelab_create_plugin");
    std::unique_ptr<kinelab::Plugin> plugin = factory();
    if (!plugin) {
      m.problem = "its factory returned no plugin";
      return nullptr;
    }
    std::shared_ptr<const kinelab::Plugin> held(plugin.release(), [lib](const kinelab::Plugin* p) { delete p; });
    if (auto why = kinelab::tools::unwritable(held->info())) {
      m.problem = *why;
      return nullptr;
    }
    return held;
  } catch (const std::exception& e) {
    m.problem = std::string("its plugin constructor or info() threw: ") + e.what();
  } catch (...) {
    m.problem = "its plugin constructor or info() threw a non-standard exception";
  }
  return nullptr;
}

// Temporary file beside the target, then rename: a reader never sees half a manifest.
void write_atomically(const fs::path& target, const std::string& text) {
  const fs::path temp = target.parent_path() / ("." + target.filename().string() + ".tmp");
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + temp.string());
  }
  std::error_code ec;
  fs::rename(temp, target, ec);
  if (ec) {
    fs::remove(temp, ec);
    throw std::runtime_error("cannot rename " + temp.string() + " to " + target.string());
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 || std::string(argv[1]).rfind('-', 0) == 0) {
    std::cerr << "usage: kinelab-manifest LIBRARY\n"
                 "Writes LIBRARY's plugin manifest (kinelab-foo.so -> kinelab-foo.manifest.json) beside it.\n";
    return 2;
  }
  const fs::path library = fs::absolute(argv[1]);
  try {
    ManifestContents m;
    m.file = library.filename().string();
    // Size and hash first: they are of the bytes as they are on disk, before loading.
    m.size = fs::file_size(library);
    m.sha256 = kinelab::tools::sha256_file(library);
    const auto plugin = read_library(library, m);
    if (plugin) m.declaration = &plugin->info();
    write_atomically(manifest_path_for(library), kinelab::tools::manifest_json(m));
    if (!plugin)
      std::cerr << "kinelab-manifest: warning: " << library.string()
                << ": no declaration in its manifest, the host will load it to check it: " << m.problem << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "kinelab-manifest: error: " << library.string() << ": " << e.what() << "\n";
    return 1;
  }
}
