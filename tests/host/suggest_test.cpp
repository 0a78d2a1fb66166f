// "Did you mean": closest_match picks the nearest candidate within max(1, length/3) edits.
#include <gtest/gtest.h>

#include "kinelab/host/suggest.hpp"

namespace {

using kinelab::host::closest_match;
using kinelab::host::did_you_mean;

const std::vector<std::string> kTop{"kinelab", "name", "description", "model", "plugin_paths", "stages"};

TEST(HostSuggest, OneTypoFindsTheKey) {
  EXPECT_EQ(closest_match("stagez", kTop), "stages");
}

TEST(HostSuggest, AdjacentTranspositionIsOneEdit) {
  // "modle" and "nmae" are one swap away; 5 and 4 letters allow max(1, n/3) = 1 edit.
  EXPECT_EQ(closest_match("modle", kTop), "model");
  EXPECT_EQ(closest_match("nmae", kTop), "name");
  EXPECT_EQ(closest_match("fixture.pionts3d", {"fixture.points3d", "fixture.points2d"}), "fixture.points3d");
}

TEST(HostSuggest, DistanceLimitIsLengthOverThree) {
  // "stages" has 6 letters: up to 2 edits are a likely typo, 3 are not.
  EXPECT_EQ(closest_match("stagXY", kTop), "stages");
  EXPECT_EQ(closest_match("stXYZs", kTop), "");
  // Short words still get one edit.
  EXPECT_EQ(closest_match("ab", {"abc"}), "abc");
  EXPECT_EQ(closest_match("ab", {"xyz"}), "");
}

TEST(HostSuggest, CaseInsensitiveAndNearestWins) {
  EXPECT_EQ(closest_match("STAGES", kTop), "stages");
  EXPECT_EQ(closest_match("frame", {"frames", "fps", "frame_rate"}), "frames");
}

TEST(HostSuggest, NothingToSuggest) {
  EXPECT_EQ(closest_match("anything", {}), "");
  EXPECT_EQ(did_you_mean("zzzzzz", kTop), "");
  EXPECT_EQ(did_you_mean("nmae", kTop), " (did you mean 'name'?)");
}

}  // namespace
