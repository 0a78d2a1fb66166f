// HashingFileBuf: the bytes it writes are the bytes given, in order, whatever the sizes of
// the writes (buffered, larger than the buffer, single characters); its SHA-256 equals
// sha256sum's of the file; a seek withdraws the hash (and OutputFolder then hashes the file
// itself); a failing write is reported; the writeback of whole 8 MiB chunks starts while
// the file is written (WritebackStarter).
#include <fcntl.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <ostream>
#include <random>

#include "host_test_helpers.hpp"
#include "kinelab/host/hashing_file_buf.hpp"
#include "kinelab/host/output_folder.hpp"

namespace {

using kinelab::host::HashingFileBuf;
using kinelab::test::TempDir;
namespace th = kinelab::test::host;

TEST(HostHashingFileBuf, WritesEveryByteInOrderAndHashesThem) {
  TempDir dir;
  std::mt19937 rng(3);
  std::string expected;
  {
    HashingFileBuf file(dir / "out.bin");
    ASSERT_TRUE(file.is_open());
    std::ostream out(&file);
    // Sizes around the 256 KiB buffer: small writes that fill it, writes that just fit or
    // just do not, one far larger, and single characters in between.
    for (std::size_t size : {1u, 100u, 262143u, 2u, 262144u, 262145u, 131072u, 5000000u, 7u, 300000u}) {
      std::string chunk(size, '\0');
      for (auto& c : chunk) c = static_cast<char>(rng());
      out.write(chunk.data(), static_cast<std::streamsize>(chunk.size()));
      out.put('|');
      expected += chunk;
      expected += '|';
    }
    EXPECT_EQ(out.tellp(), static_cast<std::streamoff>(expected.size()));  // asking where does not seek
    out.flush();
    ASSERT_TRUE(out.good());
    ASSERT_TRUE(file.close());
    ASSERT_TRUE(file.sha256().has_value());
    EXPECT_EQ(*file.sha256(), th::sha256sum(dir / "out.bin"));
  }
  EXPECT_TRUE(kinelab::test::read_file(dir / "out.bin") == expected);
}

TEST(HostHashingFileBuf, ASeekWithdrawsTheHashAndTheFolderHashesTheFile) {
  TempDir dir;
  {
    HashingFileBuf file(dir / "patched.bin");
    std::ostream out(&file);
    out << "header:????\nbody\n";
    out.seekp(7);
    out << "1234";
    ASSERT_TRUE(file.close());
    EXPECT_FALSE(file.sha256().has_value());
  }
  EXPECT_EQ(kinelab::test::read_file(dir / "patched.bin"), "header:1234\nbody\n");
  kinelab::host::OutputFolder folder(dir / "out", {});
  const auto path = folder.write("patched.txt", "s", "d", [](std::ostream& out) {
    out << "length=??\n";
    out.seekp(7);
    out << "10";
  });
  EXPECT_EQ(kinelab::test::read_file(path), "length=10\n");
  ASSERT_EQ(folder.artifacts().size(), 1u);
  EXPECT_EQ(folder.artifacts()[0].sha256, th::sha256sum(path));
}

TEST(HostHashingFileBuf, AFailedWriteIsReported) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  HashingFileBuf file("/dev/full");  // every write fails with ENOSPC
  ASSERT_TRUE(file.is_open());
  std::ostream out(&file);
  out << std::string(1 << 20, 'x');
  out.flush();
  EXPECT_FALSE(out.good());
  EXPECT_FALSE(file.close());
  EXPECT_FALSE(file.sha256().has_value());
}

TEST(HostHashingFileBuf, AFileThatCannotBeCreatedIsNotOpen) {
  TempDir dir;
  HashingFileBuf file(dir / "no" / "such" / "folder.bin");
  EXPECT_FALSE(file.is_open());
  std::ostream out(&file);
  out << "x";
  EXPECT_FALSE(out.good());
}

}  // namespace

// The kernel's writeback is started every whole 8 MiB chunk while the file is written
// (sync_file_range accepted each request), so close()'s fsync has only the tail left; the
// bytes and the hash are those of an unchunked write.
TEST(HostHashingFileBuf, StartsTheWritebackOfEachWholeChunkWhileWriting) {
  TempDir dir;
  constexpr std::int64_t chunk = kinelab::host::WritebackStarter::kDefaultChunkBytes;
  std::string block(std::size_t{1} << 20, '\0');
  std::mt19937 rng(5);
  for (auto& c : block) c = static_cast<char>(rng());
  HashingFileBuf file(dir / "big.bin");
  ASSERT_TRUE(file.is_open());
  std::ostream out(&file);
  std::string expected;
  for (int i = 0; i < 20; ++i) {  // 20 MiB in 1 MiB writes, then a few bytes
    out.write(block.data(), static_cast<std::streamsize>(block.size()));
    expected += block;
  }
  out << "tail";
  expected += "tail";
  out.flush();
  EXPECT_EQ(file.writeback_started_bytes(), 2 * chunk);  // 16 MiB of 20: whole chunks only
  ASSERT_TRUE(file.close());
  EXPECT_EQ(*file.sha256(), th::sha256sum(dir / "big.bin"));
  EXPECT_TRUE(kinelab::test::read_file(dir / "big.bin") == expected);
}

// The starter itself: whole chunks only, each started once; a descriptor that cannot take
// sync_file_range (a pipe) stops it without an error, and a stopped one starts nothing.
TEST(HostWritebackStarter, StartsWholeChunksOnceAndStopsWhereItCannot) {
  TempDir dir;
  const int fd = ::open((dir / "f.bin").c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  ASSERT_GE(fd, 0);
  const std::string bytes(12288, 'x');
  ASSERT_EQ(::write(fd, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
  kinelab::host::WritebackStarter w(fd, 4096);
  w.written_up_to(4095);
  EXPECT_EQ(w.started_bytes(), 0);
  w.written_up_to(10000);
  EXPECT_EQ(w.started_bytes(), 8192);
  w.written_up_to(12000);
  EXPECT_EQ(w.started_bytes(), 8192);
  w.written_up_to(12288);
  EXPECT_EQ(w.started_bytes(), 12288);
  w.stop();
  w.written_up_to(1 << 20);
  EXPECT_EQ(w.started_bytes(), 12288);
  ::close(fd);
  int pipe_fds[2];
  ASSERT_EQ(::pipe(pipe_fds), 0);
  kinelab::host::WritebackStarter p(pipe_fds[1], 4096);
  p.written_up_to(8192);  // ESPIPE: given up
  EXPECT_EQ(p.started_bytes(), 0);
  ::close(pipe_fds[0]);
  ::close(pipe_fds[1]);
}
