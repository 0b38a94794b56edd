// The reason for the module: a soccerbench process maps OpenCV's codec libraries
// only when it reads or writes a picture. The dynamic loader's own log
// (LD_DEBUG=libs) lists every library a process loads, dlopen()ed ones included.

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>

#include "tests/cli_fixture.h"

namespace sb {
namespace {

class CodecCli : public clitest::CliFixture {
 protected:
  /// Runs soccerbench under LD_DEBUG=libs; `libs` gets the loader's log (stderr).
  int RunLogged(const std::string& args, std::string* libs) const {
    setenv("LD_DEBUG", "libs", 1);
    std::string out;
    const int status = Run(args, &out, libs);
    unsetenv("LD_DEBUG");
    return status;
  }
  /// True when the log shows `lib` initialised ("calling init: /path/lib...").
  static bool Loads(const std::string& log, const std::string& lib) {
    std::istringstream in(log);
    for (std::string line; std::getline(in, line);) {
      const std::size_t at = line.find("calling init: ");
      if (at != std::string::npos && line.find(lib, at) != std::string::npos) return true;
    }
    return false;
  }
};

TEST_F(CodecCli, ATruthMatchWithoutPicturesMapsNoCodecLibrary) {
  std::string log;
  ASSERT_EQ(RunLogged("match --mode truth --duration 2 --seed 1 --json", &log), 0) << log;
  // The log is real: it names what the executable does link.
  ASSERT_TRUE(Loads(log, "libopencv_core")) << log.substr(0, 2000);
  EXPECT_FALSE(Loads(log, "libopencv_imgcodecs"));
  EXPECT_FALSE(Loads(log, "libopencv_videoio"));
  EXPECT_FALSE(Loads(log, "soccerbench-codec.so"));
  EXPECT_FALSE(Loads(log, "libgdal"));
}

TEST_F(CodecCli, AMatchWritingAPlotLoadsTheModule) {
  std::string log;
  ASSERT_EQ(RunLogged("match --mode truth --duration 2 --seed 1 --plot " + P("o.png"), &log), 0)
      << log.substr(log.size() > 2000 ? log.size() - 2000 : 0);
  EXPECT_TRUE(Loads(log, "soccerbench-codec.so"));
  EXPECT_TRUE(Loads(log, "libopencv_imgcodecs"));
  EXPECT_GT(Slurp(P("o.png")).size(), 1000u);
}

TEST_F(CodecCli, AMissingModuleIsNamedAndNothingIsWritten) {
  const std::string missing = P("gone/soccerbench-codec.so");
  setenv("SOCCERBENCH_CODEC_MODULE", missing.c_str(), 1);
  std::string out, err;
  const int status = Run("match --mode truth --duration 1 --plot " + P("o.png"), &out, &err);
  unsetenv("SOCCERBENCH_CODEC_MODULE");
  EXPECT_EQ(status, 1) << err;  // an installation fault, not bad input (2)
  EXPECT_NE(err.find("SOCCERBENCH_CODEC_MODULE=" + missing + " is not a file"), std::string::npos)
      << err;
  EXPECT_NE(err.find(P("o.png")), std::string::npos) << err;
  EXPECT_EQ(FileCount(), 0);
}

}  // namespace
}  // namespace sb
