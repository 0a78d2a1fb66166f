// HashingFileBuf: the bytes it writes are the bytes given, in order, whatever the sizes of
// the writes (buffered, larger than the buffer, single characters); its SHA-256 equals
// sha256sum's of the file; a seek withdraws the hash (and OutputFolder then hashes the file
// itself); a failing write is reported; a thread makes the file durable every 4 MiB while
// it is written (BackgroundFlusher).
#include <fcntl.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <ostream>
#include <chrono>
#include <random>
#include <thread>

#include "host_test_helpers.hpp"
#include "kinelab/host/background_flusher.hpp"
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

/// Polls `done` every millisecond for up to 30 s (a background fdatasync on a slow disk).
template <class F>
bool eventually(F done) {
  for (int i = 0; i < 30000; ++i) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return done();
}

// While the file is still open, a thread makes it durable chunk by chunk (every 4 MiB
// written), so close()'s fsync has only the tail left; the bytes and the hash are those of
// a file written without it.
TEST(HostHashingFileBuf, MakesTheFileDurableChunkByChunkWhileWriting) {
  TempDir dir;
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
  // The last request was made at 20 MiB (a whole 4 MiB chunk after the one at 16): it is
  // taken up without any close.
  EXPECT_TRUE(eventually([&] { return file.background_durable_bytes() == std::int64_t{20} << 20; }))
      << file.background_durable_bytes();
  ASSERT_TRUE(file.close());
  EXPECT_EQ(*file.sha256(), th::sha256sum(dir / "big.bin"));
  EXPECT_TRUE(kinelab::test::read_file(dir / "big.bin") == expected);
}

// The flusher itself: nothing is asked before a whole chunk is written; a request covers
// everything written so far; a stopped one asks nothing more; a descriptor that cannot be
// flushed (a pipe: EINVAL) ends the requests without an error.
TEST(HostBackgroundFlusher, FlushesWholeChunksAndStopsWhereItCannot) {
  TempDir dir;
  const int fd = ::open((dir / "f.bin").c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  ASSERT_GE(fd, 0);
  const std::string bytes(12288, 'x');
  ASSERT_EQ(::write(fd, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
  {
    kinelab::host::BackgroundFlusher w(fd, 4096);
    w.written_up_to(4095);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    EXPECT_EQ(w.durable_bytes(), 0);
    w.written_up_to(10000);
    EXPECT_TRUE(eventually([&] { return w.durable_bytes() == 10000; })) << w.durable_bytes();
    w.written_up_to(12000);  // less than a chunk more than the last request
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    EXPECT_EQ(w.durable_bytes(), 10000);
    w.stop();
    w.written_up_to(1 << 20);
    EXPECT_TRUE(w.finish());
    EXPECT_EQ(w.durable_bytes(), 10000);
  }
  ::close(fd);
  int pipe_fds[2];
  ASSERT_EQ(::pipe(pipe_fds), 0);
  {
    kinelab::host::BackgroundFlusher p(pipe_fds[1], 4096);
    p.written_up_to(8192);  // fdatasync: EINVAL, given up
    EXPECT_TRUE(p.finish());
    EXPECT_EQ(p.durable_bytes(), 0);
  }
  ::close(pipe_fds[0]);
  ::close(pipe_fds[1]);
}
