#pragma once
// A GoogleTest fixture giving each test a fresh temporary folder of its own (named by
// suite, test and pid, so two suites of the same tests may run at once), with helpers to
// write and read files in it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace sb::testing_util {

/// Per-test temporary folder, removed after the test.
class TempDirFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    // The pid too: two suites of the same tests (two build trees) may run at once.
    dir_ = std::filesystem::temp_directory_path() /
           (std::string("sb_test_") + info->test_suite_name() + "_" + info->name() + "_" +
            std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  /// A path inside the test's folder.
  std::string P(const std::string& name) const { return (dir_ / name).string(); }

  /// A file's whole content ("" when missing).
  static std::string Slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }

  /// Writes a text file inside the test's folder and returns its path.
  std::string Write(const std::string& name, const std::string& text) const {
    std::ofstream(P(name)) << text;
    return P(name);
  }

  /// Number of entries in the test's folder (to prove nothing half-written is left).
  int FileCount() const {
    int n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir_)) ++n;
    return n;
  }

  std::filesystem::path dir_;  ///< the test's folder
};

}  // namespace sb::testing_util
