// The codec front end against OpenCV's own imgcodecs and videoio: the module's
// files are the ones OpenCV writes, read back bit-exact; a missing, broken or
// foreign module is refused by name.

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "codec/codec.h"
#include "codec/module_abi.h"

namespace sb::codec {
namespace {

namespace fs = std::filesystem;

// A per-test folder, removed afterwards.
class CodecFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / (std::string("sb_codec_") + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string P(const std::string& name) const { return (dir_ / name).string(); }
  static std::string Slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  fs::path dir_;
};

// Every pixel value appears, in all three channels, with no two rows alike.
cv::Mat Pattern(int w, int h) {
  cv::Mat img(h, w, CV_8UC3);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      img.at<cv::Vec3b>(v, u) = cv::Vec3b(static_cast<uchar>(u * 7 + v), static_cast<uchar>(v * 13),
                                          static_cast<uchar>((u * v) ^ 0x5a));
    }
  }
  return img;
}

bool SameBits(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return false;
  for (int v = 0; v < a.rows; ++v) {
    if (std::memcmp(a.ptr(v), b.ptr(v), a.cols * a.elemSize()) != 0) return false;
  }
  return true;
}

TEST(CodecFourcc, IsOpenCvsCode) {
  static_assert(Fourcc('M', 'J', 'P', 'G') == 0x47504a4d);  // usable at compile time
  for (const char* c : {"MJPG", "mp4v", "HFYU", "FFV1"}) {
    EXPECT_EQ(Fourcc(c[0], c[1], c[2], c[3]), cv::VideoWriter::fourcc(c[0], c[1], c[2], c[3])) << c;
  }
}

TEST_F(CodecFiles, PngRoundTripIsBitExactAndTheFileIsOpenCvs) {
  const cv::Mat img = Pattern(97, 61);
  ASSERT_TRUE(WriteImage(P("a.png"), img));
  const std::string bytes = Slurp(P("a.png"));
  // The same bytes as imgcodecs linked here writes: outputs do not change with the split.
  std::vector<uchar> direct;
  ASSERT_TRUE(cv::imencode(".png", img, direct));
  EXPECT_EQ(bytes, std::string(direct.begin(), direct.end()));
  const cv::Mat back = DecodeImage(bytes, "a.png");
  EXPECT_TRUE(SameBits(back, img));
  // IMREAD_UNCHANGED: an alpha channel and 16 bits stay as stored.
  cv::Mat deep(5, 4, CV_16UC4, cv::Scalar(1000, 2000, 65535, 7));
  ASSERT_TRUE(WriteImage(P("d.png"), deep));
  EXPECT_TRUE(SameBits(DecodeImage(Slurp(P("d.png")), "d.png"), deep));
}

TEST_F(CodecFiles, ImageFailuresAnswerAsOpenCvDoes) {
  EXPECT_TRUE(DecodeImage("not an image", "x.png").empty());
  EXPECT_TRUE(HaveImageWriter("x.png"));
  EXPECT_TRUE(HaveImageWriter("x.jpg"));
  EXPECT_FALSE(HaveImageWriter("x.xyz"));
  EXPECT_FALSE(WriteImage(P("no/such/folder/a.png"), Pattern(4, 4)));
  // OpenCV throws for an extension it has no writer for: it comes back as codec::Error
  // naming the file and the module, not as an exception through the C table.
  try {
    WriteImage(P("a.xyz"), Pattern(4, 4));
    ADD_FAILURE() << "wrote a .xyz";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(P("a.xyz") + ": "), std::string::npos) << what;
    EXPECT_NE(what.find("soccerbench-codec.so"), std::string::npos) << what;
    EXPECT_NE(e.reason().find("could not find a writer"), std::string::npos) << e.reason();
  }
}

TEST_F(CodecFiles, VideoWrittenAndReadBackHasItsFramesAndSize) {
  const cv::Size size(64, 48);
  const int n = 7;
  {
    VideoWriter w;
    EXPECT_FALSE(w.IsOpened());
    ASSERT_TRUE(w.Open(P("v.avi"), Fourcc('M', 'J', 'P', 'G'), 25.0, size, true));
    ASSERT_TRUE(w.IsOpened());
    for (int k = 0; k < n; ++k) w.Write(Pattern(size.width, size.height) + cv::Scalar::all(k));
    w.Release();
    EXPECT_FALSE(w.IsOpened());
  }
  VideoReader r;
  EXPECT_FALSE(r.IsOpened());
  EXPECT_EQ(r.Get(VideoProp::kFps), 0.0);
  ASSERT_TRUE(r.Open(P("v.avi"), Backend::kFfmpeg));
  EXPECT_EQ(r.Get(VideoProp::kFrameCount), n);
  EXPECT_DOUBLE_EQ(r.Get(VideoProp::kFps), 25.0);
  ASSERT_TRUE(r.Grab());  // skips frame 0
  int frames = 1;
  cv::Mat f;
  while (r.Read(&f)) {
    EXPECT_EQ(f.size(), size);
    EXPECT_EQ(f.type(), CV_8UC3);
    ++frames;
  }
  EXPECT_EQ(frames, n);
  EXPECT_FALSE(r.Grab());

  // What videoio linked here reads from it: the same frames.
  cv::VideoCapture direct(P("v.avi"), cv::CAP_FFMPEG);
  VideoReader again;
  ASSERT_TRUE(again.Open(P("v.avi"), Backend::kFfmpeg));
  cv::Mat a, b;
  for (int k = 0; k < n; ++k) {
    ASSERT_TRUE(direct.read(a));
    ASSERT_TRUE(again.Read(&b));
    EXPECT_TRUE(SameBits(a, b)) << "frame " << k;
  }
}

TEST_F(CodecFiles, UnreadableVideosAreNotOpened) {
  std::ofstream(P("junk.avi")) << "not a video";
  VideoReader r;
  EXPECT_FALSE(r.Open(P("junk.avi"), Backend::kFfmpeg));
  EXPECT_FALSE(r.IsOpened());
  cv::Mat f(2, 2, CV_8UC3);
  EXPECT_FALSE(r.Read(&f));
  VideoWriter w;
  EXPECT_FALSE(w.Open(P("no/such/folder/v.avi"), Fourcc('M', 'J', 'P', 'G'), 25.0, {8, 8}, true));
}

// Sets an environment variable for one scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() { unsetenv(name_); }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
};

std::string FindError() {
  try {
    internal::FindModule();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(found)";
}

std::string OpenError(const std::string& path) {
  try {
    internal::OpenModule(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(opened)";
}

TEST(CodecModule, IsFoundAndOpensByDefault) {
  const std::string path = internal::FindModule();
  EXPECT_EQ(fs::path(path).filename(), "soccerbench-codec.so");
  EXPECT_NE(internal::OpenModule(path), nullptr);
}

TEST(CodecModule, AMissingModuleIsNamed) {
  const std::string missing = "/nonexistent/soccerbench-codec.so";
  ScopedEnv env("SOCCERBENCH_CODEC_MODULE", missing);
  EXPECT_NE(FindError().find("SOCCERBENCH_CODEC_MODULE=" + missing + " is not a file"),
            std::string::npos)
      << FindError();
}

TEST(CodecModule, NotAModuleOrAnotherBuildsIsRefusedByName) {
  const std::string text = (fs::temp_directory_path() / "sb_codec_not_a_module.so").string();
  std::ofstream(text) << "text";
  const std::string e1 = OpenError(text);
  EXPECT_NE(e1.find("codec: cannot load " + text + ": "), std::string::npos) << e1;
  fs::remove(text);
  const std::string e2 = OpenError(SB_CODEC_FOREIGN_MODULE);
  EXPECT_NE(e2.find(std::string("codec: ") + SB_CODEC_FOREIGN_MODULE + " has table version " +
                    std::to_string(kSbCodecAbiVersion + 1)),
            std::string::npos)
      << e2;
  EXPECT_NE(e2.find("another build"), std::string::npos) << e2;
}

}  // namespace
}  // namespace sb::codec
