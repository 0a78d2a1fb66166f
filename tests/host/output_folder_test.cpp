// OutputFolder: names stay inside the folder, inputs are never overwritten, files appear
// atomically (no temporary left behind, even when a writer throws), records hold bytes and hash;
// a group's files are flushed together and named when it ends; no file is named before the
// "running" record is flushed.
#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <future>
#include <thread>

#include <kinelab/error.hpp>

#include "host_test_helpers.hpp"
#include "kinelab/host/hashing_file_buf.hpp"
#include "kinelab/host/output_folder.hpp"

namespace {

using kinelab::host::OutputFolder;
using kinelab::test::TempDir;
namespace th = kinelab::test::host;

std::string error_of(OutputFolder& out, const std::string& name) {
  try {
    out.write(name, "s", "d", [](std::ostream& s) { s << "x"; });
  } catch (const kinelab::Error& e) {
    return e.what();
  }
  return "no error";
}

bool has_temporaries(const std::filesystem::path& dir) {
  for (const auto& f : th::files_under(dir))
    if (std::filesystem::path(f).filename().string().front() == '.' && f.find(".tmp-") != std::string::npos) return true;
  return false;
}

TEST(HostOutputFolder, RefusesNamesLeavingTheFolder) {
  TempDir dir;
  OutputFolder out(dir / "out", {});
  EXPECT_EQ(error_of(out, "../escape.txt"), "artifact name '../escape.txt' must not leave the output folder ('..')");
  EXPECT_EQ(error_of(out, "sub/../../escape.txt"),
            "artifact name 'sub/../../escape.txt' must not leave the output folder ('..')");
  EXPECT_EQ(error_of(out, (dir / "abs.txt").string()),
            "artifact name '" + (dir / "abs.txt").string() + "' must be a relative file name inside the output folder");
  EXPECT_EQ(error_of(out, ""), "artifact name '' must be a relative file name inside the output folder");
  EXPECT_FALSE(std::filesystem::exists(dir / "escape.txt"));
  EXPECT_FALSE(std::filesystem::exists(dir / "abs.txt"));
  EXPECT_TRUE(out.artifacts().empty());
}

TEST(HostOutputFolder, RefusesToOverwriteAnInput) {
  TempDir dir;
  kinelab::test::write_file(dir / "input.csv", "original\n");
  OutputFolder out(dir.path(), {dir / "input.csv"});
  const std::string canonical = th::canonical_text(dir / "input.csv");
  EXPECT_EQ(error_of(out, "input.csv"),
            "refusing to write " + canonical + ": it is an input of this run; choose another --out folder");
  // A different spelling of the same file is caught too.
  EXPECT_EQ(error_of(out, "./input.csv").rfind("refusing to write " + canonical, 0), 0u);
  EXPECT_EQ(kinelab::test::read_file(dir / "input.csv"), "original\n");
}

TEST(HostOutputFolder, WritesAtomicallyAndRecordsBytesAndHash) {
  TempDir dir;
  OutputFolder out(dir / "a" / "b", {});  // parents are created
  const auto path = out.write("sub/table.csv", "export", "a table", [](std::ostream& s) { s << "x,y\n1,2\n"; });
  EXPECT_EQ(path, std::filesystem::canonical(dir / "a" / "b") / "sub" / "table.csv");
  EXPECT_EQ(kinelab::test::read_file(path), "x,y\n1,2\n");
  const auto arts = out.artifacts();
  ASSERT_EQ(arts.size(), 1u);
  EXPECT_EQ(arts[0].path, std::filesystem::path("sub/table.csv"));
  EXPECT_EQ(arts[0].stage, "export");
  EXPECT_EQ(arts[0].description, "a table");
  EXPECT_EQ(arts[0].bytes, 8u);
  EXPECT_EQ(arts[0].sha256, th::sha256sum(path));
  EXPECT_FALSE(has_temporaries(dir.path()));
}

TEST(HostOutputFolder, WriterThatThrowsLeavesNeitherTargetNorTemporary) {
  TempDir dir;
  OutputFolder out(dir.path(), {});
  kinelab::test::write_file(dir / "kept.txt", "old\n");
  EXPECT_THROW(out.write("kept.txt", "s", "d",
                         [](std::ostream& s) {
                           s << "half";
                           s.flush();
                           throw kinelab::DataError("boom");
                         }),
               kinelab::DataError);
  EXPECT_EQ(kinelab::test::read_file(dir / "kept.txt"), "old\n");  // the old file is intact
  EXPECT_THROW(out.write("new.txt", "s", "d", [](std::ostream&) { throw std::runtime_error("boom"); }),
               std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir / "new.txt"));
  EXPECT_FALSE(has_temporaries(dir.path()));
  EXPECT_TRUE(out.artifacts().empty());
}

TEST(HostOutputFolder, FileWriterGetsATemporaryPathBesideTheTarget) {
  TempDir dir;
  OutputFolder out(dir.path(), {});
  std::filesystem::path seen;
  const auto path = out.write_file("image.svg", "render", "an image", [&](const std::filesystem::path& temp) {
    seen = temp;
    EXPECT_FALSE(std::filesystem::exists(dir / "image.svg"));  // not visible before the rename
    std::ofstream(temp) << "<svg/>";
  });
  EXPECT_EQ(seen.parent_path(), path.parent_path());
  EXPECT_EQ(seen.filename().string().rfind(".image.svg.tmp-", 0), 0u) << seen;
  EXPECT_EQ(kinelab::test::read_file(path), "<svg/>");
  EXPECT_FALSE(std::filesystem::exists(seen));
  // A writer that writes nothing is an error, not an empty artifact.
  try {
    out.write_file("nothing.bin", "render", "d", [](const std::filesystem::path&) {});
    FAIL() << "no error";
  } catch (const kinelab::Error& e) {
    EXPECT_STREQ(e.what(), "the writer of nothing.bin wrote no file");
  }
}

TEST(HostOutputFolder, WritingANameTwiceKeepsOneRecord) {
  TempDir dir;
  OutputFolder out(dir.path(), {});
  out.write("a.txt", "s", "first", [](std::ostream& s) { s << "1"; });
  out.write("a.txt", "s", "second", [](std::ostream& s) { s << "22"; });
  const auto arts = out.artifacts();
  ASSERT_EQ(arts.size(), 1u);
  EXPECT_EQ(arts[0].description, "second");
  EXPECT_EQ(arts[0].bytes, 2u);
}

// The folders renamed into are flushed once, by sync_folders (before run.json lists the
// files): it flushes each folder that got a file, and says which one it could not flush.
// A folder removed behind the writer's back cannot be opened, so its flush must fail
// (and stay pending, so a second call fails the same way rather than claiming success).
TEST(HostOutputFolder, SyncFoldersFlushesEveryFolderRenamedIntoAndNamesOneItCannot) {
  TempDir dir;
  OutputFolder out(dir.path(), {});
  out.write("a.txt", "s", "top", [](std::ostream& s) { s << "1"; });
  out.write("sub/b.txt", "s", "nested", [](std::ostream& s) { s << "2"; });
  EXPECT_NO_THROW(out.sync_folders());
  EXPECT_NO_THROW(out.sync_folders());  // nothing pending
  out.write("gone/c.txt", "s", "nested", [](std::ostream& s) { s << "3"; });
  std::filesystem::remove_all(dir / "gone");
  for (int attempt = 0; attempt < 2; ++attempt) {
    try {
      out.sync_folders();
      FAIL() << "expected an error for the removed folder";
    } catch (const kinelab::Error& e) {
      EXPECT_NE(std::string(e.what()).find("gone"), std::string::npos) << e.what();
    }
  }
}

TEST(HostOutputFolder, WriteFileAtomically) {
  TempDir dir;
  kinelab::host::write_file_atomically(dir / "run.json", "{}\n");
  EXPECT_EQ(kinelab::test::read_file(dir / "run.json"), "{}\n");
  EXPECT_EQ(th::files_under(dir.path()), std::vector<std::string>{"run.json"});
}

// The flush made beside run.json's own (the folder's, in a run) runs before the rename, and
// when it fails the old file stays and no temporary file is left.
TEST(HostOutputFolder, WriteFileAtomicallyRenamesOnlyAfterTheFlushBesideIt) {
  TempDir dir;
  kinelab::test::write_file(dir / "run.json", "old\n");
  bool ran = false;
  kinelab::host::write_file_atomically(dir / "run.json", "new\n", [&] {
    EXPECT_EQ(kinelab::test::read_file(dir / "run.json"), "old\n");  // not renamed yet
    ran = true;
  });
  EXPECT_TRUE(ran);
  EXPECT_EQ(kinelab::test::read_file(dir / "run.json"), "new\n");
  EXPECT_THROW(kinelab::host::write_file_atomically(dir / "run.json", "newer\n",
                                                    [] { throw kinelab::Error("cannot flush the folder"); }),
               kinelab::Error);
  EXPECT_EQ(kinelab::test::read_file(dir / "run.json"), "new\n");
  EXPECT_EQ(th::files_under(dir.path()), std::vector<std::string>{"run.json"});
}

TEST(HostOutputFolder, SymbolicLinkPlantedInTheFolderCannotCarryAWriteOut) {
  TempDir dir;
  std::filesystem::create_directories(dir / "elsewhere");
  kinelab::test::write_file(dir / "elsewhere" / "victim.csv", "precious\n");
  kinelab::test::write_file(dir / "input.csv", "input\n");
  std::filesystem::create_directories(dir / "out");
  // A folder link (out/sub -> elsewhere) and file links under final names.
  std::filesystem::create_directory_symlink(dir / "elsewhere", dir / "out" / "sub");
  std::filesystem::create_symlink(dir / "elsewhere" / "victim.csv", dir / "out" / "table.csv");
  std::filesystem::create_symlink(dir / "input.csv", dir / "out" / "copy.csv");
  std::filesystem::create_symlink(dir / "out" / "kept.csv", dir / "out" / "inner.csv");  // even inside
  OutputFolder out(dir / "out", {dir / "input.csv"});
  const auto real_out = std::filesystem::canonical(dir / "out");
  EXPECT_EQ(error_of(out, "sub/victim.csv"),
            "refusing to write 'sub/victim.csv': " + (real_out / "sub").string() + " leads out of the output folder " +
                real_out.string() + " (a symbolic link?); remove the link");
  EXPECT_EQ(error_of(out, "table.csv"),
            "refusing to write " + (real_out / "table.csv").string() + ": it is a symbolic link (to " +
                th::canonical_text(dir / "elsewhere" / "victim.csv") +
                "); kinelab writes only real files inside the output folder; remove the link");
  EXPECT_EQ(error_of(out, "copy.csv").rfind("refusing to write " + (real_out / "copy.csv").string() + ": it is a symbolic link", 0), 0u);
  EXPECT_EQ(error_of(out, "inner.csv").rfind("refusing to write " + (real_out / "inner.csv").string() + ": it is a symbolic link", 0), 0u);
  // write_file (a plugin writing by path) goes through the same check.
  EXPECT_THROW(out.write_file("sub/image.png", "s", "d", [](const std::filesystem::path& p) { std::ofstream(p) << "x"; }),
               kinelab::Error);
  // Nothing outside changed, nothing was written through a link, no temporary is left.
  EXPECT_EQ(kinelab::test::read_file(dir / "elsewhere" / "victim.csv"), "precious\n");
  EXPECT_EQ(kinelab::test::read_file(dir / "input.csv"), "input\n");
  EXPECT_EQ(th::files_under(dir / "elsewhere"), std::vector<std::string>{"victim.csv"});
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "out" / "table.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "kept.csv"));
  EXPECT_FALSE(has_temporaries(dir.path()));
  EXPECT_TRUE(out.artifacts().empty());
  // A real subfolder is fine.
  EXPECT_EQ(out.write("real/table.csv", "s", "d", [](std::ostream& s) { s << "x"; }), real_out / "real" / "table.csv");
}

TEST(HostOutputFolder, LinksDeeperInTheNameAreResolvedAndRecordedNamesAreNormal) {
  // The folder check looks only at the parts of a name below the (canonical) output folder:
  // a link two levels down is still seen, one that stays inside is followed, and "." parts
  // or a folder made by the write itself give the plain relative name in the record.
  TempDir dir;
  std::filesystem::create_directories(dir / "elsewhere");
  std::filesystem::create_directories(dir / "out" / "real" / "inner");
  std::filesystem::create_directory_symlink(dir / "elsewhere", dir / "out" / "real" / "away");
  std::filesystem::create_directory_symlink(dir / "out" / "real" / "inner", dir / "out" / "alias");
  OutputFolder out(dir / "out", {});
  const auto real_out = std::filesystem::canonical(dir / "out");
  EXPECT_EQ(error_of(out, "real/away/x.csv"),
            "refusing to write 'real/away/x.csv': " + (real_out / "real" / "away").string() +
                " leads out of the output folder " + real_out.string() + " (a symbolic link?); remove the link");
  EXPECT_EQ(error_of(out, "real/away/new/x.csv").rfind("refusing to write 'real/away/new/x.csv': ", 0), 0u);
  auto text = [](std::ostream& s) { s << "x"; };
  EXPECT_EQ(out.write("alias/a.csv", "s", "d", text), real_out / "real" / "inner" / "a.csv");
  EXPECT_EQ(out.write("./real/./b.csv", "s", "d", text), real_out / "real" / "b.csv");
  EXPECT_EQ(out.write("made/here/c.csv", "s", "d", text), real_out / "made" / "here" / "c.csv");
  std::vector<std::string> recorded;
  for (const auto& a : out.artifacts()) recorded.push_back(a.path.string());
  EXPECT_EQ(recorded, (std::vector<std::string>{"real/inner/a.csv", "real/b.csv", "made/here/c.csv"}));
  EXPECT_EQ(th::files_under(dir / "elsewhere"), std::vector<std::string>{});
}

TEST(HostOutputFolder, TemporaryFileIsNeverOpenedThroughASymbolicLink) {
  // HashingFileBuf opens with O_NOFOLLOW: a link planted under a temporary name is refused.
  TempDir dir;
  kinelab::test::write_file(dir / "victim.txt", "precious\n");
  std::filesystem::create_symlink(dir / "victim.txt", dir / "link.tmp");
  kinelab::host::HashingFileBuf file(dir / "link.tmp");
  EXPECT_FALSE(file.is_open());
  EXPECT_EQ(kinelab::test::read_file(dir / "victim.txt"), "precious\n");
}

}  // namespace

// A group (one stage's files): nothing reaches its final name before end_group, which
// flushes every file and then renames them in the order written, recording each as write()
// does outside a group (bytes, hash of what is on disk, stage, description).
TEST(HostOutputFolderGroup, FilesReachTheirNamesWhenTheGroupEndsInOrderWithTheirRecords) {
  TempDir dir;
  OutputFolder out(dir.path(), {});
  out.begin_group();
  const auto a = out.write("a.csv", "export", "first", [](std::ostream& s) { s << "1,2\n"; });
  const auto b = out.write_file("sub/b.svg", "render", "second", [](const std::filesystem::path& t) {
    std::ofstream(t) << "<svg/>";
  });
  out.write("a.csv", "export", "again", [](std::ostream& s) { s << "3,4,5\n"; });  // the later one wins
  EXPECT_FALSE(std::filesystem::exists(a));
  EXPECT_FALSE(std::filesystem::exists(b));
  EXPECT_TRUE(has_temporaries(dir.path()));
  EXPECT_TRUE(out.artifacts().empty());
  out.end_group();
  EXPECT_EQ(kinelab::test::read_file(a), "3,4,5\n");
  EXPECT_EQ(kinelab::test::read_file(b), "<svg/>");
  EXPECT_FALSE(has_temporaries(dir.path()));
  const auto arts = out.artifacts();
  ASSERT_EQ(arts.size(), 2u);
  EXPECT_EQ(arts[0].path, std::filesystem::path("a.csv"));
  EXPECT_EQ(arts[0].description, "again");
  EXPECT_EQ(arts[0].bytes, 6u);
  EXPECT_EQ(arts[0].sha256, th::sha256sum(a));
  EXPECT_EQ(arts[1].path, std::filesystem::path("sub/b.svg"));
  EXPECT_EQ(arts[1].stage, "render");
  EXPECT_EQ(arts[1].sha256, th::sha256sum(b));  // write_file's bytes are hashed from the file
  EXPECT_NO_THROW(out.sync_folders());
  // After the group, writes are committed at once again.
  const auto c = out.write("c.txt", "s", "d", [](std::ostream& s) { s << "c"; });
  EXPECT_EQ(kinelab::test::read_file(c), "c");
}

// end_group flushes each file before its rename: a file that cannot be flushed (its
// temporary removed behind the writer's back) is never renamed and is named in the error;
// the group's other files are still committed.
TEST(HostOutputFolderGroup, AFileThatCannotBeFlushedIsNotRenamedAndTheOthersAre) {
  TempDir dir;
  OutputFolder out(dir.path(), {});
  out.begin_group();
  out.write("kept.txt", "s", "d", [](std::ostream& s) { s << "kept"; });
  std::filesystem::path temp;
  out.write_file("lost.txt", "s", "d", [&](const std::filesystem::path& t) {
    temp = t;
    std::ofstream(t) << "lost";
  });
  std::filesystem::remove(temp);
  try {
    out.end_group();
    FAIL() << "expected an error for the removed temporary file";
  } catch (const kinelab::Error& e) {
    EXPECT_NE(std::string(e.what()).find(temp.filename().string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "lost.txt"));
  EXPECT_EQ(kinelab::test::read_file(dir / "kept.txt"), "kept");
  ASSERT_EQ(out.artifacts().size(), 1u);
  EXPECT_EQ(out.artifacts()[0].path, std::filesystem::path("kept.txt"));
}

// A group left open (a run that threw) is committed by the destructor, as write() would
// have committed each file: finished files are not lost.
TEST(HostOutputFolderGroup, AnOpenGroupIsCommittedWhenTheFolderCloses) {
  TempDir dir;
  {
    OutputFolder out(dir.path(), {});
    out.begin_group();
    out.write("late.txt", "s", "d", [](std::ostream& s) { s << "late"; });
  }
  EXPECT_EQ(kinelab::test::read_file(dir / "late.txt"), "late");
  EXPECT_FALSE(has_temporaries(dir.path()));
}

// Renames wait for the flush of run.json's "running" record (flush_before_renames): while
// it has not ended no file gets its name, and when it failed no file ever does (its error
// is thrown by every write and by sync_folders); the temporary file is removed.
TEST(HostOutputFolderGate, NoFileIsRenamedBeforeTheRecordIsFlushedNorAfterItsFlushFailed) {
  TempDir dir;
  OutputFolder out(dir.path(), {});
  std::promise<void> flushed;
  out.flush_before_renames(flushed.get_future().share());
  std::atomic<bool> returned{false};
  std::thread writer([&] {
    out.write("a.txt", "s", "d", [](std::ostream& s) { s << "a"; });
    returned = true;
  });
  // The writer cannot return before the promise is kept (it waits in the rename).
  EXPECT_FALSE(returned.load());
  EXPECT_FALSE(std::filesystem::exists(dir / "a.txt"));
  flushed.set_value();
  writer.join();
  EXPECT_TRUE(returned.load());
  EXPECT_EQ(kinelab::test::read_file(dir / "a.txt"), "a");

  std::promise<void> failed;
  failed.set_exception(std::make_exception_ptr(kinelab::Error("cannot flush run.json to disk: EIO")));
  out.flush_before_renames(failed.get_future().share());
  for (int attempt = 0; attempt < 2; ++attempt)
    EXPECT_THROW(out.write("b.txt", "s", "d", [](std::ostream& s) { s << "b"; }), kinelab::Error);
  EXPECT_THROW(out.sync_folders(), kinelab::Error);
  EXPECT_FALSE(std::filesystem::exists(dir / "b.txt"));
  EXPECT_FALSE(has_temporaries(dir.path()));
  ASSERT_EQ(out.artifacts().size(), 1u);
}
