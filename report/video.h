#pragma once
// Writes the match as a video: camera frames with the vision overlay in
// vision mode, a top-view schematic in truth mode.

#include <memory>
#include <string>

#include <opencv2/videoio.hpp>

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
  cv::VideoWriter writer_;
  int frames_ = 0;
  bool closed_ = false;
  double t0_s_ = -1e300, t1_s_ = 1e300;
};

}  // namespace sb::report
