// Whether a display is available (DISPLAY or WAYLAND_DISPLAY set and not empty) reaches a
// plugin at validate time (StageSetup) and at run time (StageContext), so an interactive
// plugin refuses clearly in CI or over ssh.
#include <gtest/gtest.h>

#include "host_test_helpers.hpp"

namespace {

namespace th = kinelab::test::host;
using kinelab::test::TempDir;
using kinelab::test::write_file;

std::vector<std::string> env_with(const std::string& display, const std::string& wayland) {
  auto env = th::plugin_env({th::fixture_dir("good")});
  env.push_back("DISPLAY=" + display);
  env.push_back("WAYLAND_DISPLAY=" + wayland);
  return env;
}

TEST(HostDisplay, ValidateRefusesAnInteractiveStageWithoutDisplay) {
  TempDir dir;
  write_file(dir / "p.yaml",
             "kinelab: 1\nname: gui\nstages:\n  - {id: gui, use: fixture.slow, with: {needs_display: true, duration_s: 0.05}}\n");
  const auto none = th::cli({"validate", (dir / "p.yaml").string()}, env_with("", ""));
  EXPECT_EQ(none.exit_code, 2) << none.err;
  EXPECT_NE(none.err.find("p.yaml:4:"), std::string::npos) << none.err;
  EXPECT_NE(none.err.find("no display is available"), std::string::npos) << none.err;
  for (const auto& [display, wayland] : {std::pair<std::string, std::string>{":42", ""}, {"", "wayland-0"}}) {
    const auto ok = th::cli({"validate", (dir / "p.yaml").string()}, env_with(display, wayland));
    EXPECT_EQ(ok.exit_code, 0) << display << wayland << ok.err;
  }
}

TEST(HostDisplay, StageContextSaysWhetherADisplayIsAvailable) {
  TempDir dir;
  write_file(dir / "p.yaml", "kinelab: 1\nname: d\nstages:\n  - {id: slow, use: fixture.slow, with: {duration_s: 0.05}}\n");
  const auto off = th::cli({"run", (dir / "p.yaml").string(), "--out", (dir / "a").string()}, env_with("", ""));
  EXPECT_NE(off.err.find("slow stage started; display unavailable"), std::string::npos) << off.err;
  const auto on = th::cli({"run", (dir / "p.yaml").string(), "--out", (dir / "b").string()}, env_with(":42", ""));
  EXPECT_NE(on.err.find("slow stage started; display available"), std::string::npos) << on.err;
}

}  // namespace
