#pragma once
// A GoogleTest fixture that runs the soccerbench binary (SB_SOCCERBENCH) in a
// fresh temporary folder per test and captures its exit code and output.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace sb::clitest {

/// Per-test temporary folder plus a runner for `soccerbench ARGS`.
class CliFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    // The pid too: two suites of the same tests (two build trees) may run at once.
    dir_ = std::filesystem::temp_directory_path() /
           (std::string("sb_cli_") + info->test_suite_name() + "_" + info->name() + "_" +
            std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  /// Runs soccerbench with `args`; returns the exit code, fills stdout and stderr.
  int Run(const std::string& args, std::string* out, std::string* err) const {
    const std::string o = P("stdout.txt"), e = P("stderr.txt");
    const std::string cmd = std::string(SB_SOCCERBENCH) + " " + args + " >" + o + " 2>" + e;
    const int status = std::system(cmd.c_str());
    *out = Slurp(o);
    *err = Slurp(e);
    std::filesystem::remove(o);
    std::filesystem::remove(e);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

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

}  // namespace sb::clitest
