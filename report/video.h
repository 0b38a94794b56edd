#pragma once
// Writes the match as a video: camera frames with the vision overlay in
// vision mode, a top-view schematic in truth mode.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "codec/codec.h"
#include "common/choice.h"
#include "common/field.h"
#include "match/observer.h"
#include "report/trajectory.h"

namespace sb::report {

/// Width of the legend strip right of the picture in a --record video.
inline constexpr int kLegendWidth = 208;

/// Draws the tag that marks a picture as our overlay video (black and white 8 px
/// cells on the 16 px grid at the bottom-right corner, which MJPG keeps intact).
void DrawOverlayTag(cv::Mat& img);
/// True when `img` carries that tag (a camera frame never does).
bool HasOverlayTag(const cv::Mat& img);

/// Records frames into .avi (MJPG) or .mp4 (mp4v, when the OpenCV backend has it):
/// the picture with its marks, the robots' labels (id and skill phase, laid out so
/// none covers another), and a legend strip on the right with the time, the score,
/// what each mark means and the overlay tag.
class VideoRecorder : public match::MatchObserver {
 public:
  /// Opens `path` (written to a temporary, renamed by Close()). `camera_size` is the
  /// frame size in vision mode; in truth mode (camera_size empty) a schematic is drawn.
  /// The video is kLegendWidth wider. Throws ConfigError when the container / codec
  /// is not available.
  VideoRecorder(const std::string& path, cv::Size camera_size, const FieldGeometry& field,
                const RobotParams& robot, const BallParams& ball, double fps = 1000.0 / 35.0);
  ~VideoRecorder() override;
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  /// Wants the camera frames.
  bool WantsFrames() const override { return true; }
  /// Only those it records.
  bool WantsFrameAt(double time_s) const override;
  /// Writes one frame.
  void OnFrame(const FrameInfo& info) override;
  /// Records only frames captured in [t0_s, t1_s] (default: the whole match).
  void SetTimeRange(double t0_s, double t1_s) { ranges_ = {{t0_s, t1_s}}; }
  /// Records only frames captured in one of the [t0, t1] windows.
  void SetTimeRanges(std::vector<std::pair<double, double>> ranges) { ranges_ = std::move(ranges); }
  /// Finishes the file and moves it into place.
  void Close();
  /// Frames written.
  int frames() const { return frames_; }
  /// The box of every text in the last frame written (the tests check none overlaps).
  const std::vector<cv::Rect>& last_text_boxes() const { return last_boxes_; }

 private:
  std::string path_, tmp_;
  cv::Size size_;  // the picture; the video adds the legend strip
  bool schematic_;
  FieldGeometry field_;
  RobotParams robot_;
  BallParams ball_;
  FieldView view_;
  cv::Mat background_;
  codec::VideoWriter writer_;
  int frames_ = 0;
  bool closed_ = false;
  std::vector<std::pair<double, double>> ranges_{{-1e300, 1e300}};
  std::vector<cv::Rect> last_boxes_;
};

/// Seconds of a --record-range goals video.
inline constexpr double kGoalVideoS = 20.0;

/// The windows of a --record-range goals video of a match of `duration_s` with goals at
/// `goal_times_s` (ascending): the kGoalVideoS around the first two goals when they are
/// at most 14 s apart (centred on them), else 10 s around each (8 s before, 2 s after);
/// one goal: 15 s before it and 5 s after; no goal: the first kGoalVideoS. Windows are
/// moved inside the match and cover all of a shorter one.
std::vector<std::pair<double, double>> GoalWindows(const std::vector<double>& goal_times_s,
                                                   double duration_s);

/// Codecs for the raw camera video.
enum class RawCodec {
  kHuffyuv,  ///< HuffYUV RGB, lossless and quick to decode
  kFfv1,     ///< FFV1, lossless and smaller (the default; docs/notes/video.md)
  kMjpg,     ///< Motion JPEG, lossy with 4:2:0 chroma (what cheap cameras give)
};

/// Records the camera frames as the vision saw them (no overlay), one video frame per
/// control frame, so frame k of the video is row k of the `--log` trajectory CSV; a
/// dropped frame is written black. Vision mode only.
class RawVideoRecorder : public match::MatchObserver {
 public:
  /// Opens `path` (.avi or .mkv; written to a temporary, renamed by Close()). Throws
  /// ConfigError when the container / codec is not available.
  RawVideoRecorder(const std::string& path, cv::Size size, RawCodec codec, double fps);
  ~RawVideoRecorder() override;
  RawVideoRecorder(const RawVideoRecorder&) = delete;
  RawVideoRecorder& operator=(const RawVideoRecorder&) = delete;

  /// Wants the camera frames.
  bool WantsFrames() const override { return true; }
  /// Writes one frame.
  void OnFrame(const FrameInfo& info) override;
  /// Finishes the file and moves it into place.
  void Close();
  /// Frames written.
  int frames() const { return frames_; }

 private:
  std::string path_, tmp_;
  cv::Size size_;
  codec::VideoWriter writer_;
  int frames_ = 0;
  bool closed_ = false;
};

}  // namespace sb::report

/// Names of the raw video codecs ("huffyuv", "ffv1", "mjpg").
template <>
struct sb::ChoiceTable<sb::report::RawCodec> {
  static constexpr std::array<std::pair<report::RawCodec, const char*>, 3> kNames{
      {{report::RawCodec::kHuffyuv, "huffyuv"},
       {report::RawCodec::kFfv1, "ffv1"},
       {report::RawCodec::kMjpg, "mjpg"}}};
};
