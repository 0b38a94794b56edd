// The static scene is rasterised in the soccerbench-scene child process: the call
// list's encoding, the child's answers (pixels or a message), and what a renderer
// process no longer maps.

#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

#include "sim/camera/gl_client.h"
#include "sim/camera/gl_list.h"
#include "sim/camera/renderer.h"
#include "tests/camera/test_util.h"

extern char** environ;

namespace sb::camera {
namespace {

gl::Job SmallJob() {
  gl::Job j;
  j.width = 8;
  j.height = 6;
  j.projection[0] = j.projection[5] = j.projection[10] = j.projection[15] = 1.0;
  j.modelview[0] = j.modelview[5] = j.modelview[10] = j.modelview[15] = 1.0;
  j.clear_rgba = {0.0f, 0.0f, 1.0f, 1.0f};
  j.Depth(gl::DepthFunc::kAlways);
  j.Color(10, 200, 30);
  j.Begin(gl::Primitive::kQuads);  // the left half of the viewport
  j.Vertex(-1, -1, 0);
  j.Vertex(0, -1, 0);
  j.Vertex(0, 1, 0);
  j.Vertex(-1, 1, 0);
  j.End();
  return j;
}

TEST(GlList, RoundTripKeepsEveryCallExactly) {
  gl::Job j = SmallJob();
  j.Vertex(0.1 + 1e-12, -3.7e-9, 12345.678901234567);
  const gl::Job k = gl::DecodeJob(gl::EncodeJob(j));
  EXPECT_EQ(k.width, j.width);
  EXPECT_EQ(k.height, j.height);
  EXPECT_EQ(k.projection, j.projection);
  EXPECT_EQ(k.modelview, j.modelview);
  EXPECT_EQ(k.clear_rgba, j.clear_rgba);
  ASSERT_EQ(k.calls.size(), j.calls.size());
  for (std::size_t i = 0; i < j.calls.size(); ++i) {
    EXPECT_EQ(k.calls[i].op, j.calls[i].op);
    EXPECT_EQ(k.calls[i].x, j.calls[i].x);  // bit-exact doubles
    EXPECT_EQ(k.calls[i].y, j.calls[i].y);
    EXPECT_EQ(k.calls[i].z, j.calls[i].z);
  }
}

void ExpectRefused(const std::string& bytes, const std::string& says) {
  try {
    gl::DecodeJob(bytes);
    ADD_FAILURE() << "accepted; expected: " << says;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
  }
}

TEST(GlList, MalformedJobsAreRefusedByName) {
  const std::string good = gl::EncodeJob(SmallJob());
  ExpectRefused("", "bad magic");
  ExpectRefused("not a job at all", "bad magic");
  ExpectRefused(good.substr(0, good.size() - 1), "bytes of calls");
  ExpectRefused(good.substr(0, 30), "truncated");
  std::string wide = good;
  const std::int32_t side = gl::kMaxSide + 1;
  std::memcpy(wide.data() + 8, &side, 4);
  ExpectRefused(wide, "outside 1..16384");
  std::string op = good;
  op[good.size() - gl::kCallBytes] = 9;  // the last call's op
  ExpectRefused(op, "unknown op 9");
  gl::Job nan = SmallJob();
  nan.Vertex(std::nan(""), 0, 0);
  ExpectRefused(gl::EncodeJob(nan), "non-finite");
  gl::Job prim = SmallJob();
  prim.calls.push_back({gl::Op::kBegin, 7.0, 0, 0});
  ExpectRefused(gl::EncodeJob(prim), "out of range");
}

TEST(GlList, ReplyHeaderRoundTrip) {
  int status = -1;
  std::uint64_t bytes = 0;
  gl::DecodeReplyHeader(gl::EncodeReplyHeader(3, 1234567), &status, &bytes);
  EXPECT_EQ(status, 3);
  EXPECT_EQ(bytes, 1234567u);
  EXPECT_THROW(gl::DecodeReplyHeader("short", &status, &bytes), std::invalid_argument);
}

TEST(SceneHelper, RasterisesTheJobItIsGiven) {
  const cv::Mat rgba = internal::RasteriseInChild(SmallJob());
  ASSERT_EQ(rgba.rows, 6);
  ASSERT_EQ(rgba.cols, 8);
  for (int v = 0; v < 6; ++v) {
    for (int u = 0; u < 8; ++u) {
      const cv::Vec4b p = rgba.at<cv::Vec4b>(v, u);
      const cv::Vec4b want = u < 4 ? cv::Vec4b(10, 200, 30, 255) : cv::Vec4b(0, 0, 255, 255);
      EXPECT_EQ(p, want) << u << "," << v;
    }
  }
}

/// Runs the helper on raw bytes, as the camera does; returns its status and message.
void RunHelperOn(const std::string& bytes, int* status, std::string* message) {
  int sv[2];
  ASSERT_EQ(socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv), 0);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, sv[1], 3);
  const std::string path = internal::SceneHelperPath();
  char* argv[] = {const_cast<char*>(path.c_str()), const_cast<char*>("--fd"),
                  const_cast<char*>("3"), nullptr};
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, path.c_str(), &fa, nullptr, argv, environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  close(sv[1]);
  ASSERT_EQ(send(sv[0], bytes.data(), bytes.size(), MSG_NOSIGNAL),
            static_cast<ssize_t>(bytes.size()));
  shutdown(sv[0], SHUT_WR);
  std::string reply;
  char buf[4096];
  for (ssize_t n; (n = recv(sv[0], buf, sizeof buf, 0)) > 0;) reply.append(buf, n);
  close(sv[0]);
  int st = 0;
  waitpid(pid, &st, 0);
  EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 1) << st;
  ASSERT_GE(reply.size(), gl::kReplyHeaderBytes);
  std::uint64_t n = 0;
  gl::DecodeReplyHeader(reply.substr(0, gl::kReplyHeaderBytes), status, &n);
  *message = reply.substr(gl::kReplyHeaderBytes);
  EXPECT_EQ(message->size(), n);
}

TEST(SceneHelper, AnswersGarbageWithAMessage) {
  int status = 0;
  std::string msg;
  RunHelperOn(
      "\x7f"
      "ELF garbage",
      &status, &msg);
  EXPECT_EQ(status, 1);
  EXPECT_NE(msg.find("bad magic"), std::string::npos) << msg;
}

TEST(SceneHelper, AFailingOrMissingRasteriserIsNamed) {
  const std::string missing = "/nonexistent/soccerbench-scene";
  setenv("SOCCERBENCH_SCENE_HELPER", missing.c_str(), 1);
  try {
    Renderer r(testing::CleanConfig(), 1);
    ADD_FAILURE() << "built without a rasteriser";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing + " is not an executable file"), std::string::npos)
        << e.what();
  }
  // A program that exits without answering (status 1).
  setenv("SOCCERBENCH_SCENE_HELPER", "/bin/false", 1);
  try {
    Renderer r(testing::CleanConfig(), 1);
    ADD_FAILURE() << "built with a rasteriser that never answered";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/bin/false: ended (status 1) without an answer"),
              std::string::npos)
        << e.what();
  }
  unsetenv("SOCCERBENCH_SCENE_HELPER");
}

TEST(SceneHelper, ARendererProcessMapsNeitherOsmesaNorLlvm) {
  // The memory budget of a match (docs/BENCHMARKS.md) rests on this: libOSMesa
  // brings libLLVM, ~50 MB resident as soon as it is loaded.
  Renderer r(testing::CleanConfig(), 1);
  ASSERT_FALSE(r.background().empty());
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line)) {
    EXPECT_EQ(line.find("libOSMesa"), std::string::npos) << line;
    EXPECT_EQ(line.find("libLLVM"), std::string::npos) << line;
  }
}

}  // namespace
}  // namespace sb::camera
