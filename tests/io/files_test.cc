// Atomic output files: a mkstemp temporary in the target's folder, the target's mode
// kept, no temporary left behind, and two writers of one target never mixing.
#include "io/files.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/temp_dir_fixture.h"

namespace sb::io {
namespace {

using FilesTest = sb::testing_util::TempDirFixture;

mode_t ModeOf(const std::string& path) {
  struct stat st {};
  EXPECT_EQ(::stat(path.c_str(), &st), 0) << path;
  return st.st_mode & 07777;
}

TEST_F(FilesTest, TwoThreadsWritingOneTargetNeverMixOrCollide) {
  // With a pid-only temporary name both threads wrote one temporary: a torn file, or a
  // rename of a file the other thread had already renamed away.
  const std::string target = P("out.json");
  const std::string a(200000, 'a'), b(300000, 'b');
  auto writer = [&](const std::string& text) {
    for (int i = 0; i < 40; ++i) WriteFileAtomic(target, text);
  };
  std::thread ta(writer, a), tb(writer, b);
  ta.join();
  tb.join();
  const std::string got = Slurp(target);
  EXPECT_TRUE(got == a || got == b) << got.size() << " bytes, mixed";
  EXPECT_EQ(FileCount(), 1);  // no temporary left
}

TEST_F(FilesTest, AnExistingTargetKeepsItsModeAndANewOneGetsTheUmasks) {
  const std::string target = Write("kept.yaml", "old\n");
  ASSERT_EQ(::chmod(target.c_str(), 0640), 0);
  WriteFileAtomic(target, "new\n");
  EXPECT_EQ(Slurp(target), "new\n");
  EXPECT_EQ(ModeOf(target), 0640u);
  const mode_t mask = ::umask(022);  // read it (single-threaded here), then restore
  ::umask(mask);
  WriteFileAtomic(P("fresh.yaml"), "x\n");
  EXPECT_EQ(ModeOf(P("fresh.yaml")), 0666u & ~mask);  // not mkstemp's 0600
}

TEST_F(FilesTest, TempPathForIsUniqueBesideTheTargetWithItsExtension) {
  const std::string t1 = TempPathFor(P("frame.png")), t2 = TempPathFor(P("frame.png"));
  EXPECT_NE(t1, t2);
  EXPECT_EQ(std::filesystem::path(t1).parent_path(), dir_);
  EXPECT_EQ(std::filesystem::path(t1).extension(), ".png");
  EXPECT_TRUE(std::filesystem::exists(t1));  // made by mkstemps: no other writer can take it
  CommitTemp(t1, P("frame.png"));
  EXPECT_TRUE(std::filesystem::exists(P("frame.png")));
  EXPECT_FALSE(std::filesystem::exists(t1));
  std::filesystem::remove(t2);
  EXPECT_EQ(FileCount(), 1);
}

TEST_F(FilesTest, AFailedCommitRemovesItsTemporary) {
  // The rename cannot replace a folder with files in it.
  std::filesystem::create_directory(P("out.json"));
  Write("out.json/inside", "x");
  const std::string tmp = TempPathFor(P("out.json"));
  EXPECT_THROW(CommitTemp(tmp, P("out.json")), ConfigError);
  EXPECT_FALSE(std::filesystem::exists(tmp));
  EXPECT_EQ(FileCount(), 1);  // the folder only
  // A folder that does not exist: refused before anything is made.
  EXPECT_THROW(WriteFileAtomic(P("no/such/x.json"), "{}"), ConfigError);
  EXPECT_EQ(FileCount(), 1);
}

}  // namespace
}  // namespace sb::io
