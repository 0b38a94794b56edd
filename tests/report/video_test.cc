#include "report/video.h"

#include <gtest/gtest.h>

#include <opencv2/videoio.hpp>

#include <cstdlib>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>

#include "io/files.h"
#include "report/labels.h"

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

// A truth-mode (schematic) video of robots crowded round the ball, their phases set.
TEST(VideoRecorderTest, LegendAndLabelsThatNeverOverlapAndTheOverlayTag) {
  const fs::path dir = TempDir("overlay");
  const std::string path = (dir / "m.avi").string();
  const FieldGeometry f;
  WorldState w;
  for (int i = 0; i < kNumRobots; ++i) {
    w.robots[i].active = true;
    // Touching in a row: every label wants the same place.
    w.robots[i].pose = {0.1 + 0.08 * (i % 3), 0.08 * (i / 3), 0.0};
  }
  w.ball.pos = {0.0, 0.0};
  static const char* const kPhases[] = {"goalkeep", "approach", "shoot",
                                        "defend",   "support",  "clear"};
  match::FrameInfo info;
  info.truth = &w;
  for (int i = 0; i < kNumRobots; ++i) info.phases[i] = kPhases[i];
  VideoRecorder rec(path, {}, f, RobotParams{}, BallParams{}, 25.0);
  rec.SetTimeRanges({{0.0, 0.1}, {1.0, 1.06}});
  EXPECT_TRUE(rec.WantsFrames());
  EXPECT_TRUE(rec.WantsFrameAt(0.05));
  EXPECT_FALSE(rec.WantsFrameAt(0.5)) << "between the windows: windowed rendering stays on";
  EXPECT_TRUE(rec.WantsFrameAt(1.0));
  for (int k = 0; k < 40; ++k) {
    info.time_s = 0.035 * k;
    rec.OnFrame(info);
  }
  EXPECT_EQ(rec.frames(), 3 + 2);  // 0, 0.035, 0.07; 1.015, 1.05
  const std::vector<cv::Rect>& boxes = rec.last_text_boxes();
  EXPECT_FALSE(AnyOverlap(boxes));
  EXPECT_GE(boxes.size(), 6u + 10u) << "six robot labels and the legend";
  rec.Close();
  cv::VideoCapture in(path);
  ASSERT_TRUE(in.isOpened());
  cv::Mat frame;
  ASSERT_TRUE(in.read(frame));
  FieldView v;
  v.px_per_m = 400.0;
  v.margin_m = 0.05;
  EXPECT_EQ(frame.cols, v.ImageSize(f).width + kLegendWidth) << "the legend strip";
  EXPECT_TRUE(HasOverlayTag(frame)) << "the tag survives MJPG";
  if (std::getenv("SB_VIDEO_TEST_DUMP")) cv::imwrite(std::getenv("SB_VIDEO_TEST_DUMP"), frame);
  // Not on camera-like pictures: noise, a plain grey, the picture without its strip.
  EXPECT_FALSE(HasOverlayTag(Noise(3)));
  EXPECT_FALSE(HasOverlayTag(cv::Mat(480, 640, CV_8UC3, cv::Scalar(128, 128, 128))));
  EXPECT_FALSE(HasOverlayTag(frame(cv::Rect(0, 0, frame.cols - kLegendWidth, frame.rows)).clone()));
  fs::remove_all(dir);
}

TEST(GoalWindowsTest, AroundTheFirstTwoGoalsInsideTheMatch) {
  using W = std::vector<std::pair<double, double>>;
  EXPECT_EQ(GoalWindows({}, 300.0), (W{{0.0, 20.0}})) << "no goal: the first 20 s";
  EXPECT_EQ(GoalWindows({}, 8.0), (W{{0.0, 8.0}})) << "all of a shorter match";
  EXPECT_EQ(GoalWindows({100.0}, 300.0), (W{{85.0, 105.0}}));
  EXPECT_EQ(GoalWindows({184.0, 194.0, 250.0}, 300.0), (W{{179.0, 199.0}})) << "centred on both";
  EXPECT_EQ(GoalWindows({50.0, 120.0}, 300.0), (W{{42.0, 52.0}, {112.0, 122.0}})) << "far apart";
  EXPECT_EQ(GoalWindows({3.0, 7.0}, 300.0), (W{{0.0, 20.0}})) << "moved inside the match";
  EXPECT_EQ(GoalWindows({299.0}, 300.0), (W{{280.0, 300.0}}));
}

}  // namespace
}  // namespace sb::report
