// The disk cache of the scene rasteriser's answers: a hit gives the child's bytes
// without a child; a changed job, program, library, environment or a damaged entry
// is a miss; "off" writes nothing. The rasteriser is run through a wrapper script
// that counts its starts.

#include "sim/camera/scene_cache.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "sim/camera/gl_client.h"
#include "sim/camera/renderer.h"
#include "tests/camera/test_util.h"

namespace sb::camera {
namespace {

namespace fs = std::filesystem;
using internal::FileId;

/// Sets an environment variable for the scope, then restores it.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_) {
      setenv(name_, old_->c_str(), 1);
    } else {
      unsetenv(name_);
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

class SceneCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sb_scene_cache_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // A copy of the rasteriser (so the test can change it) behind a counting wrapper.
    const std::string real = [] {
      unsetenv("SOCCERBENCH_SCENE_HELPER");
      return internal::SceneHelperPath();
    }();
    helper_ = (dir_ / "soccerbench-scene").string();
    fs::copy_file(real, helper_);
    wrapper_ = (dir_ / "wrap.sh").string();
    std::ofstream(wrapper_) << "#!/bin/sh\necho start >> " << (dir_ / "starts.log").string()
                            << "\nexec " << helper_ << " \"$@\"\n";
    fs::permissions(wrapper_, fs::perms::owner_all);
    cache_ = (dir_ / "cache").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Builds the default camera's static scene and returns its background.
  cv::Mat Background() const {
    const CameraConfig c;
    const Renderer r(c, 1, BuildStaticScene(c));
    return r.background().clone();
  }
  int Starts() const {
    std::ifstream in(dir_ / "starts.log");
    int n = 0;
    for (std::string line; std::getline(in, line);) ++n;
    return n;
  }
  std::vector<fs::path> Entries() const {
    std::vector<fs::path> out;
    if (!fs::exists(cache_)) return out;
    for (const auto& e : fs::directory_iterator(cache_)) out.push_back(e.path());
    return out;
  }

  fs::path dir_;
  std::string helper_, wrapper_, cache_;
};

double MaxDiff(const cv::Mat& a, const cv::Mat& b) { return cv::norm(a, b, cv::NORM_INF); }

TEST_F(SceneCacheTest, ASecondBuildRunsNoChildAndGivesTheSameBytes) {
  const ScopedEnv h("SOCCERBENCH_SCENE_HELPER", wrapper_);
  cv::Mat uncached;
  {
    const ScopedEnv off("SOCCERBENCH_CACHE_DIR", "off");
    uncached = Background();
  }
  ASSERT_EQ(Starts(), 1);
  const ScopedEnv c("SOCCERBENCH_CACHE_DIR", cache_);
  const cv::Mat first = Background();
  EXPECT_EQ(Starts(), 2);
  ASSERT_EQ(Entries().size(), 1u);
  const cv::Mat second = Background();
  EXPECT_EQ(Starts(), 2) << "a hit must not start the rasteriser";
  EXPECT_EQ(MaxDiff(first, uncached), 0.0);
  EXPECT_EQ(MaxDiff(second, uncached), 0.0);
}

TEST_F(SceneCacheTest, AChangedProgramOrEnvironmentIsAMiss) {
  const ScopedEnv h("SOCCERBENCH_SCENE_HELPER", wrapper_);
  const ScopedEnv c("SOCCERBENCH_CACHE_DIR", cache_);
  const cv::Mat first = Background();
  ASSERT_EQ(Starts(), 1);
  // The rasteriser's program is one of the files the entry depends on.
  fs::last_write_time(helper_, fs::last_write_time(helper_) + std::chrono::seconds(5));
  const cv::Mat after_touch = Background();
  EXPECT_EQ(Starts(), 2);
  Background();
  EXPECT_EQ(Starts(), 2);  // the new entry is used
  {
    const ScopedEnv m("MESA_SB_TEST_VARIABLE", "1");
    Background();
    EXPECT_EQ(Starts(), 3);
  }
  EXPECT_EQ(MaxDiff(first, after_touch), 0.0);
}

TEST_F(SceneCacheTest, ADamagedEntryIsAMissAndIsRewritten) {
  const ScopedEnv h("SOCCERBENCH_SCENE_HELPER", wrapper_);
  const ScopedEnv c("SOCCERBENCH_CACHE_DIR", cache_);
  const cv::Mat first = Background();
  ASSERT_EQ(Entries().size(), 1u);
  const fs::path entry = Entries()[0];
  {
    std::fstream f(entry, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(fs::file_size(entry) / 2));
    f.put('\x5a');  // a pixel byte: the checksum no longer matches
  }
  const cv::Mat again = Background();
  EXPECT_EQ(Starts(), 2);
  EXPECT_EQ(MaxDiff(first, again), 0.0);
  fs::resize_file(entry, fs::file_size(entry) - 3);  // cut short
  Background();
  EXPECT_EQ(Starts(), 3);
  Background();
  EXPECT_EQ(Starts(), 3);
}

TEST_F(SceneCacheTest, OffWritesNothingAndAlwaysRunsTheChild) {
  const ScopedEnv h("SOCCERBENCH_SCENE_HELPER", wrapper_);
  const ScopedEnv c("SOCCERBENCH_CACHE_DIR", "off");
  Background();
  Background();
  EXPECT_EQ(Starts(), 2);
  EXPECT_TRUE(Entries().empty());
}

// The entry format through the functions themselves: dependencies are checked by
// identity, other jobs and programs miss, and only the newest entries are kept.
TEST_F(SceneCacheTest, EntriesDependOnJobProgramAndFilesAndArePruned) {
  const std::string dep = (dir_ / "dep.so").string();
  std::ofstream(dep) << "v1";
  const std::vector<FileId> deps = {*internal::Identify(dep)};
  cv::Mat rgba(3, 4, CV_8UC4);
  cv::randu(rgba, 0, 256);
  ASSERT_TRUE(internal::StoreScene(cache_, "job", "/prog", deps, rgba));
  const auto hit = internal::LoadScene(cache_, "job", "/prog", 4, 3);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(MaxDiff(*hit, rgba), 0.0);
  EXPECT_FALSE(internal::LoadScene(cache_, "job2", "/prog", 4, 3).has_value());
  EXPECT_FALSE(internal::LoadScene(cache_, "job", "/other", 4, 3).has_value());
  EXPECT_FALSE(internal::LoadScene(cache_, "job", "/prog", 3, 4).has_value());
  std::ofstream(dep) << "v2, longer";  // the library changed
  EXPECT_FALSE(internal::LoadScene(cache_, "job", "/prog", 4, 3).has_value());
  for (int i = 0; i < internal::kMaxSceneEntries + 5; ++i) {
    ASSERT_TRUE(internal::StoreScene(cache_, "job" + std::to_string(i), "/prog",
                                     {*internal::Identify(dep)}, rgba));
  }
  EXPECT_EQ(static_cast<int>(Entries().size()), internal::kMaxSceneEntries);
  // An unwritable folder is no cache, not an error.
  EXPECT_FALSE(internal::StoreScene("/proc/sb-no-such-dir", "job", "/prog", deps, rgba));
}

TEST_F(SceneCacheTest, TheChildsMappedFilesIncludeItsProgramAndLibraries) {
  const std::vector<FileId> self = internal::MappedFiles(::getpid());
  bool libc = false;
  for (const FileId& f : self) libc = libc || f.path.find("libc.so") != std::string::npos;
  EXPECT_TRUE(libc);
  for (const FileId& f : self) EXPECT_EQ(f.path.find("/dev/"), std::string::npos) << f.path;
}

}  // namespace
}  // namespace sb::camera
