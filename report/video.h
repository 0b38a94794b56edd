#pragma once
// Writes the match as a video: camera frames with the vision overlay in
// vision mode, a top-view schematic in truth mode.

#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "codec/codec.h"
#include "common/choice.h"
#include "common/field.h"
#include "match/observer.h"
#include "report/trajectory.h"

namespace sb::report {

/// Records frames into .avi (MJPG) or .mp4 (mp4v, when the OpenCV backend has it).
class VideoRecorder : public match::MatchObserver {
 public:
  /// Opens `path` (written to a temporary, renamed by Close()). `camera_size` is the
  /// frame size in vision mode; in truth mode (camera_size empty) a schematic is drawn.
  /// Throws ConfigError when the container / codec is not available.
  VideoRecorder(const std::string& path, cv::Size camera_size, const FieldGeometry& field,
                const RobotParams& robot, const BallParams& ball, double fps = 1000.0 / 35.0);
  ~VideoRecorder() override;
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  /// Wants the camera frames.
  bool WantsFrames() const override { return true; }
  /// Writes one frame.
  void OnFrame(const FrameInfo& info) override;
  /// Records only frames captured in [t0_s, t1_s] (default: the whole match).
  void SetTimeRange(double t0_s, double t1_s) {
    t0_s_ = t0_s;
    t1_s_ = t1_s;
  }
  /// Finishes the file and moves it into place.
  void Close();
  /// Frames written.
  int frames() const { return frames_; }

 private:
  std::string path_, tmp_;
  cv::Size size_;
  bool schematic_;
  FieldGeometry field_;
  RobotParams robot_;
  BallParams ball_;
  FieldView view_;
  cv::Mat background_;
  codec::VideoWriter writer_;
  int frames_ = 0;
  bool closed_ = false;
  double t0_s_ = -1e300, t1_s_ = 1e300;
};

/// Codecs for the raw camera video.
enum class RawCodec {
  kHuffyuv,  ///< HuffYUV RGB, lossless and quick to decode (the default)
  kFfv1,     ///< FFV1, lossless, 20% smaller, 5x slower to decode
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
