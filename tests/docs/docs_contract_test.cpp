// The pages that explain the plugin contract name all of it: docs/data-kinds.md has a
// section for every data kind the SDK defines, docs/writing-a-plugin.md mentions every
// method of StageContext (parsed from sdk/include/kinelab/plugin.hpp), and docs/rendering.md
// names every fixed plane of the render library. A kind, method or plane added without its
// documentation fails here.
#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

#include <kinelab/data.hpp>
#include <kinelab/render/axonometric.hpp>

#include "support/test_support.hpp"

namespace {

using kinelab::test::read_file;
using kinelab::test::source_dir;

TEST(DocsContract, DataKindsPageHasASectionForEveryKind) {
  const std::string page = read_file(source_dir() / "docs" / "data-kinds.md");
  int kinds = 0;
  // DataKind is append-only from 1; to_string gives "invalid" past the last kind.
  for (int k = 1; k < 64; ++k) {
    const std::string name(kinelab::to_string(static_cast<kinelab::DataKind>(k)));
    if (name == "invalid") break;
    ++kinds;
    EXPECT_NE(page.find("\n## " + name), std::string::npos) << "docs/data-kinds.md has no '## " << name << "' section";
  }
  EXPECT_GE(kinds, 7) << "fewer data kinds than SDK 0.3 defines";
}

TEST(DocsContract, WritingAPluginMentionsEveryStageContextMethod) {
  const std::string header = read_file(source_dir() / "sdk" / "include" / "kinelab" / "plugin.hpp");
  const auto begin = header.find("class KINELAB_SDK_EXPORT StageContext");
  ASSERT_NE(begin, std::string::npos);
  const auto end = header.find("\n};", begin);
  ASSERT_NE(end, std::string::npos);
  const std::string body = header.substr(begin, end - begin);
  const std::regex method(R"(virtual\s+[^;(]*?\b(\w+)\s*\()");
  std::vector<std::string> names;
  for (std::sregex_iterator it(body.begin(), body.end(), method), last; it != last; ++it)
    if ((*it)[1] != "StageContext") names.push_back((*it)[1]);
  ASSERT_GE(names.size(), 9u) << body;  // stage_id ... display_available in SDK 0.3
  const std::string page = read_file(source_dir() / "docs" / "writing-a-plugin.md");
  for (const auto& n : names)
    EXPECT_NE(page.find(n + "("), std::string::npos) << "docs/writing-a-plugin.md never mentions StageContext::" << n;
}

TEST(DocsContract, RenderingPageNamesEveryFixedPlane) {
  const std::string page = read_file(source_dir() / "docs" / "rendering.md");
  for (auto plane : {kinelab::render::Plane::sagittal, kinelab::render::Plane::frontal, kinelab::render::Plane::transverse}) {
    const std::string name(kinelab::render::plane_name(plane));
    EXPECT_NE(page.find(name), std::string::npos) << "docs/rendering.md does not name the " << name << " plane";
  }
}

}  // namespace
