// The host's SHA-256 against the FIPS 180-2 / NIST CAVS example vectors.
#include <gtest/gtest.h>

#include <string>

#include "host_test_helpers.hpp"
#include "kinelab/host/sha256.hpp"

namespace {

using kinelab::host::Sha256;
using kinelab::host::sha256_hex;

TEST(HostSha256, EmptyMessage) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(HostSha256, Abc) {
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(HostSha256, TwoBlockMessage448Bits) {
  // 56 bytes: the padding no longer fits the first block.
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(HostSha256, Message896Bits) {
  EXPECT_EQ(sha256_hex("abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklmnopqklmnopqrlmnopqrs"
                       "mnopqrstnopqrstu"),
            "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
}

TEST(HostSha256, OneMillionA) {
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(HostSha256, IncrementalUpdatesInUnevenChunksMatchOneShot) {
  // One million 'a' fed in chunks of 1, 63, 64, 65, 127 ... bytes crosses every buffer boundary case.
  const std::string data(1000000, 'a');
  Sha256 h;
  std::size_t pos = 0, chunk = 1;
  while (pos < data.size()) {
    const std::size_t n = std::min(chunk, data.size() - pos);
    h.update(data.data() + pos, n);
    pos += n;
    chunk = chunk * 7 % 131 + 1;
  }
  EXPECT_EQ(h.hex(), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(HostSha256, FileHashEqualsSha256sum) {
  kinelab::test::TempDir dir;
  std::string bytes;
  for (int i = 0; i < 200000; ++i) bytes += static_cast<char>((i * 131) % 256);  // every byte value, > 64 KiB buffer
  kinelab::test::write_file(dir / "bytes.bin", bytes);
  EXPECT_EQ(kinelab::host::sha256_file(dir / "bytes.bin"), kinelab::test::host::sha256sum(dir / "bytes.bin"));
  EXPECT_EQ(kinelab::host::sha256_file(dir / "bytes.bin"), sha256_hex(bytes));
}

TEST(HostSha256, MissingFileThrows) {
  kinelab::test::TempDir dir;
  EXPECT_THROW(kinelab::host::sha256_file(dir / "absent"), std::runtime_error);
}

}  // namespace

// The SHA-extension code (used when the processor has it) and the portable code agree on
// every length from 0 to 300 bytes and on a long message fed in uneven pieces.
TEST(HostSha256, HardwareAndPortableAgree) {
  std::string data;
  std::uint32_t x = 12345;
  for (int i = 0; i < 70000; ++i) {
    x = x * 1664525u + 1013904223u;
    data.push_back(static_cast<char>(x >> 24));
  }
  for (std::size_t n = 0; n <= 300; ++n) {
    kinelab::host::Sha256 hw(true), sw(false);
    hw.update(data.data(), n);
    sw.update(data.data(), n);
    ASSERT_EQ(hw.hex(), sw.hex()) << "length " << n;
  }
  kinelab::host::Sha256 hw(true), sw(false);
  for (std::size_t pos = 0, step = 1; pos < data.size(); pos += step, step = step * 3 % 997 + 1) {
    const std::size_t n = std::min(step, data.size() - pos);
    hw.update(data.data() + pos, n);
    sw.update(data.data() + pos, n);
  }
  EXPECT_EQ(hw.hex(), sw.hex());
  RecordProperty("hardware", kinelab::host::Sha256::hardware_available() ? "yes" : "no");
}
