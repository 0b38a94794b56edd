#include "report/video.h"

#include <gtest/gtest.h>

#include <opencv2/videoio.hpp>

#include <filesystem>

#include "io/files.h"

namespace sb::report {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("sb_video_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A noisy frame (what the lossless codecs must keep byte for byte).
cv::Mat Noise(int seed) {
  cv::Mat m(48, 64, CV_8UC3);
  cv::setRNGSeed(seed);
  cv::randu(m, 0, 256);
  return m;
}

double MaxDiff(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  double lo = 0, hi = 0;
  cv::minMaxLoc(d.reshape(1), &lo, &hi);
  return hi;
}

TEST(RawVideoRecorderTest, KeepsTheFramesExactlyAndADroppedOneBlack) {
  for (const RawCodec codec : {RawCodec::kHuffyuv, RawCodec::kFfv1, RawCodec::kMjpg}) {
    SCOPED_TRACE(ChoiceName(codec));
    const fs::path dir = TempDir(ChoiceName(codec));
    const std::string path = (dir / "raw.avi").string();
    const std::vector<cv::Mat> frames = {Noise(1), Noise(2)};
    {
      RawVideoRecorder rec(path, frames[0].size(), codec, 1000.0 / 35.0);
      match::FrameInfo info;
      info.raw_frame = &frames[0];
      rec.OnFrame(info);
      info.raw_frame = nullptr;  // dropped
      rec.OnFrame(info);
      info.raw_frame = &frames[1];
      rec.OnFrame(info);
      EXPECT_FALSE(fs::exists(path)) << "only a temporary until Close";
      rec.Close();
      EXPECT_EQ(rec.frames(), 3);
    }
    cv::VideoCapture in(path, cv::CAP_FFMPEG);
    ASSERT_TRUE(in.isOpened());
    std::vector<cv::Mat> back;
    for (cv::Mat f; in.read(f);) back.push_back(f.clone());
    ASSERT_EQ(back.size(), 3u);
    EXPECT_EQ(cv::countNonZero(back[1].reshape(1)), 0);
    if (codec == RawCodec::kMjpg) {
      EXPECT_GT(MaxDiff(back[0], frames[0]), 10.0);  // lossy: why it is not the default
    } else {
      EXPECT_EQ(MaxDiff(back[0], frames[0]), 0.0);
      EXPECT_EQ(MaxDiff(back[2], frames[1]), 0.0);
    }
    fs::remove_all(dir);
  }
}

TEST(RawVideoRecorderTest, RefusesOtherContainersAndLeavesNothing) {
  const fs::path dir = TempDir("refuse");
  EXPECT_THROW(RawVideoRecorder((dir / "raw.mp4").string(), {64, 48}, RawCodec::kHuffyuv, 25.0),
               io::ConfigError);
  EXPECT_THROW(RawVideoRecorder((dir / "raw.avi").string(), {}, RawCodec::kHuffyuv, 25.0),
               io::ConfigError);
  {
    RawVideoRecorder abandoned((dir / "raw.mkv").string(), {64, 48}, RawCodec::kFfv1, 25.0);
  }  // never closed: its temporary goes
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sb::report
