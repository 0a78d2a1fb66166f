// PluginRegistry in process: fixtures load, plugins and stages keep their library loaded
// after the registry is gone, and a folder scanned twice is not a duplicate.
#include <gtest/gtest.h>

#include <memory>

#include "host_test_helpers.hpp"
#include "kinelab/host/plugin_registry.hpp"

namespace {

using kinelab::host::PluginRegistry;
using kinelab::host::SearchOrigin;
namespace th = kinelab::test::host;

TEST(HostRegistry, LoadsEveryGoodFixture) {
  PluginRegistry registry;
  registry.scan({th::fixture_dir("good"), SearchOrigin::command_line});
  EXPECT_TRUE(registry.refused().empty()) << registry.refused().front().text();
  const std::vector<std::string> expected{"fixture.buggy", "fixture.calibration", "fixture.events", "fixture.exporter", "fixture.fail", "fixture.metric", "fixture.pair", "fixture.passthrough", "fixture.picky", "fixture.points2d", "fixture.points3d", "fixture.qt_text", "fixture.reconstruct", "fixture.renderer", "fixture.slow", "fixture.sync", "fixture.two_trials", "fixture.vtk_points"};
  EXPECT_EQ(registry.names(), expected);
  const auto* p = registry.find("fixture.points3d");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->file, th::fixture_library("good", "points3d"));
  EXPECT_EQ(p->origin, SearchOrigin::command_line);
  EXPECT_EQ(p->abi.sdk_major, kinelab::current_abi_record().sdk_major);
}

TEST(HostRegistry, AScanLoadsNoLibraryAndFindLoadsOnlyTheOneAskedFor) {
  PluginRegistry registry(PluginRegistry::LoadPolicy::lazy);
  registry.scan({th::fixture_dir("good"), SearchOrigin::command_line});
  for (const auto* p : registry.plugins()) EXPECT_FALSE(p->loaded()) << p->info().name;
  const auto* declared = registry.declared("fixture.metric");
  ASSERT_NE(declared, nullptr);
  EXPECT_EQ(declared->info().summary, "One coordinate of one landmark as a series (host test fixture)");
  EXPECT_TRUE(declared->manifest_note.empty()) << declared->manifest_note;
  const auto* found = registry.find("fixture.metric");
  ASSERT_EQ(found, declared);
  ASSERT_TRUE(found->loaded());
  EXPECT_EQ(&found->info(), &found->plugin->info());  // the library's own declaration now
  EXPECT_FALSE(found->manifest_differs);
  for (const auto* p : registry.plugins()) {
    if (p->info().name == "fixture.metric") continue;
    EXPECT_FALSE(p->loaded()) << p->info().name;
  }
}

TEST(HostRegistry, LoadAllLoadsEveryLibraryAtScanTime) {
  PluginRegistry registry(PluginRegistry::LoadPolicy::all);
  registry.scan({th::fixture_dir("good"), SearchOrigin::command_line});
  ASSERT_FALSE(registry.plugins().empty());
  for (const auto* p : registry.plugins()) {
    EXPECT_TRUE(p->loaded()) << p->info().name;
    EXPECT_TRUE(p->manifest_note.empty()) << p->manifest_note;
  }
}

TEST(HostRegistry, PluginAndStageOutliveTheRegistry) {
  std::shared_ptr<const kinelab::Plugin> plugin;
  {
    PluginRegistry registry;
    registry.scan({th::fixture_dir("good"), SearchOrigin::command_line});
    ASSERT_NE(registry.find("fixture.picky"), nullptr);
    plugin = registry.find("fixture.picky")->plugin;
  }
  // The registry (and its handles on the libraries) is gone; the plugin's deleter still
  // holds its library, so its code is callable.
  EXPECT_EQ(plugin->info().name, "fixture.picky");
  auto stage = plugin->create(kinelab::Params({{"low", kinelab::Value(0.0)}, {"high", kinelab::Value(2.0)}}), {});
  ASSERT_NE(stage, nullptr);
  try {
    plugin->create(kinelab::Params({{"low", kinelab::Value(3.0)}, {"high", kinelab::Value(2.0)}}), {});
    FAIL() << "no ParamError";
  } catch (const kinelab::ParamError& e) {  // caught by type across the library boundary
    EXPECT_EQ(e.param(), "high");
    EXPECT_STREQ(e.what(), "high (2 m) must be greater than low (3 m)");
  }
}

TEST(HostRegistry, SameFolderTwiceIsNotADuplicate) {
  PluginRegistry registry;
  registry.scan({th::fixture_dir("good"), SearchOrigin::environment});
  registry.scan({th::fixture_dir("good") / "." , SearchOrigin::command_line});
  EXPECT_TRUE(registry.refused().empty());
  EXPECT_FALSE(registry.conflict("fixture.points3d").has_value());
  ASSERT_NE(registry.find("fixture.points3d"), nullptr);
  EXPECT_EQ(registry.find("fixture.points3d")->origin, SearchOrigin::environment);  // the first one wins
  EXPECT_EQ(registry.searched().size(), 2u);
}

TEST(HostRegistry, MissingFoldersAreRefusedOnlyWhenAskedFor) {
  kinelab::test::TempDir dir;
  PluginRegistry registry;
  registry.scan({dir / "absent-bundle", SearchOrigin::bundle});
  EXPECT_TRUE(registry.refused().empty());  // a build without the stock bundle is fine
  registry.scan({dir / "absent", SearchOrigin::command_line});
  ASSERT_EQ(registry.refused().size(), 1u);
  EXPECT_EQ(registry.refused()[0].text(), (dir / "absent").string() + ": refused: plugin folder from --plugin-path does not exist");
}

}  // namespace
