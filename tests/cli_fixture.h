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

#include "tests/temp_dir_fixture.h"

namespace sb::clitest {

/// Per-test temporary folder (TempDirFixture) plus a runner for `soccerbench ARGS`.
class CliFixture : public testing_util::TempDirFixture {
 protected:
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
};

}  // namespace sb::clitest
