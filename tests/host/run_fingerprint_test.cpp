// The run fingerprint computed on its low-priority thread (BackgroundFingerprint, what
// `kinelab run` uses) is the one computed in line (what `kinelab batch` compares it with to
// reuse a trial); each input's hash is sha256sum's, across sha256_file's 1 MiB reads; a
// file that cannot be read is "missing" in both.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <string>

#include "host_test_helpers.hpp"
#include "kinelab/host/run_fingerprint.hpp"

namespace {

using kinelab::host::BackgroundFingerprint;
using kinelab::host::FileHashCache;
using kinelab::host::ValidatedPipeline;
using kinelab::test::TempDir;
namespace th = kinelab::test::host;

void write_bytes(const std::filesystem::path& file, std::size_t size, unsigned seed) {
  std::string bytes(size, '\0');
  std::mt19937 rng(seed);
  for (auto& c : bytes) c = static_cast<char>(rng());
  std::ofstream(file, std::ios::binary) << bytes;
}

TEST(HostRunFingerprint, TheBackgroundThreadGivesTheInLineFingerprint) {
  TempDir dir;
  write_bytes(dir / "cam_a.csv", (std::size_t{7} << 19) + 13, 1);  // 3.5 MiB and a few bytes
  write_bytes(dir / "cam_b.csv", 1000, 2);
  ValidatedPipeline pipeline;
  pipeline.config.text = "kinelab: 1\nname: fingerprint\n";
  pipeline.input_files = {dir.path() / "cam_b.csv", dir.path() / "cam_a.csv", dir.path() / "absent.csv",
                         dir.path() / "cam_a.csv"};
  FileHashCache in_line_cache, background_cache;
  const auto in_line = kinelab::host::run_fingerprint(pipeline, in_line_cache);
  BackgroundFingerprint task(pipeline, background_cache);
  const auto background = task.get();
  EXPECT_EQ(background.sha256, in_line.sha256);
  EXPECT_EQ(background.text, in_line.text);
  ASSERT_EQ(background.inputs.size(), 3u);  // sorted, each once
  EXPECT_EQ(background.inputs, in_line.inputs);
  EXPECT_EQ(background.inputs[0].first, (dir / "absent.csv").string());
  EXPECT_EQ(background.inputs[0].second, "missing");
  EXPECT_EQ(background.inputs[1].second, th::sha256sum(dir / "cam_a.csv"));
  EXPECT_EQ(background.inputs[2].second, th::sha256sum(dir / "cam_b.csv"));
  // A changed input changes the fingerprint (the cache looks at size and time).
  write_bytes(dir / "cam_b.csv", 1001, 3);
  BackgroundFingerprint again(pipeline, background_cache);
  EXPECT_NE(again.get().sha256, in_line.sha256);
}

}  // namespace
