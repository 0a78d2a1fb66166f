// The SDK version rule of abi_mismatch (kinelab/abi.hpp) on synthetic records: the majors
// must match; while the major is 0 the minors must match too; from 1.0 on an older minor of
// the same major is accepted and a newer one refused. The patch never matters. The fixture
// plugins of tests/host (older_minor, newer_minor) check the 0.x branch through the host.
#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <string>

#include <kinelab/abi.hpp>

namespace {

kinelab::AbiRecord record(std::uint32_t major, std::uint32_t minor, std::uint32_t patch = 0) {
  kinelab::AbiRecord r = kinelab::current_abi_record();
  r.sdk_major = major;
  r.sdk_minor = minor;
  r.sdk_patch = patch;
  return r;
}

std::string reason(const std::optional<std::string>& mismatch) { return mismatch.value_or("(accepted)"); }

TEST(AbiVersionRule, ThisSdkIsA0xMinorAndAcceptsItsOwnRecord) {
  const auto host = kinelab::current_abi_record();
  EXPECT_EQ(host.sdk_major, 0u) << "the 0.x tests below describe the rule of this SDK; update them for 1.0";
  EXPECT_EQ(kinelab::abi_mismatch(host, host), std::nullopt);
}

TEST(AbiVersionRule, ZeroMajorRefusesAnOlderMinor) {
  EXPECT_EQ(reason(kinelab::abi_mismatch(record(0, 2), record(0, 3))),
            "built for kinelab SDK 0.2, this host is SDK 0.3; rebuild the plugin against this SDK");
}

TEST(AbiVersionRule, ZeroMajorRefusesANewerMinor) {
  EXPECT_EQ(reason(kinelab::abi_mismatch(record(0, 4), record(0, 3))),
            "built for kinelab SDK 0.4, this host is SDK 0.3; rebuild the plugin against this SDK");
}

TEST(AbiVersionRule, PatchLevelsDoNotMatter) {
  EXPECT_EQ(kinelab::abi_mismatch(record(0, 3, 0), record(0, 3, 7)), std::nullopt);
  EXPECT_EQ(kinelab::abi_mismatch(record(0, 3, 7), record(0, 3, 0)), std::nullopt);
  EXPECT_EQ(kinelab::abi_mismatch(record(1, 2, 9), record(1, 2, 0)), std::nullopt);
}

TEST(AbiVersionRule, OneMajorAcceptsAnOlderMinor) {
  EXPECT_EQ(kinelab::abi_mismatch(record(1, 2), record(1, 3)), std::nullopt);
  EXPECT_EQ(kinelab::abi_mismatch(record(1, 0), record(1, 3)), std::nullopt);
}

TEST(AbiVersionRule, OneMajorRefusesANewerMinor) {
  EXPECT_EQ(reason(kinelab::abi_mismatch(record(1, 4), record(1, 3))),
            "built for kinelab SDK 1.4, this host is SDK 1.3; rebuild the plugin against this SDK");
}

TEST(AbiVersionRule, AnotherMajorIsRefusedEitherWay) {
  EXPECT_EQ(reason(kinelab::abi_mismatch(record(0, 3), record(1, 0))),
            "built for kinelab SDK 0.x, this host is SDK 1.x; rebuild the plugin against this SDK");
  EXPECT_EQ(reason(kinelab::abi_mismatch(record(2, 0), record(1, 5))),
            "built for kinelab SDK 2.x, this host is SDK 1.x; rebuild the plugin against this SDK");
}

}  // namespace
