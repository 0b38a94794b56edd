#include "report/video.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <opencv2/imgproc.hpp>

#include "io/files.h"

namespace sb::report {

VideoRecorder::VideoRecorder(const std::string& path, cv::Size camera_size,
                             const FieldGeometry& field, const RobotParams& robot,
                             const BallParams& ball, double fps)
    : path_(path), schematic_(camera_size.area() == 0), field_(field), robot_(robot), ball_(ball) {
  view_.px_per_m = 400.0;
  view_.margin_m = 0.05;
  if (schematic_) {
    background_ = DrawField(field_, view_);
    size_ = background_.size();
  } else {
    size_ = camera_size;
  }
  const std::string ext = std::filesystem::path(path).extension().string();
  int fourcc = 0;
  if (ext == ".avi") {
    fourcc = codec::Fourcc('M', 'J', 'P', 'G');
  } else if (ext == ".mp4") {
    fourcc = codec::Fourcc('m', 'p', '4', 'v');
  } else {
    throw io::ConfigError(path + ": --record needs a .avi or .mp4 file name");
  }
  tmp_ = io::TempPathFor(path);  // after the checks: a refusal leaves no temporary
  try {
    writer_.Open(tmp_, fourcc, fps, size_, true);
  } catch (const codec::Error& e) {
    std::remove(tmp_.c_str());
    throw io::ConfigError(path + ": cannot open the video writer: " + e.reason());
  }
  if (!writer_.IsOpened()) {
    std::remove(tmp_.c_str());
    throw io::ConfigError(path + ": this OpenCV build cannot write " + ext +
                          (ext == ".mp4" ? " (no mp4v encoder in the videoio backend; use .avi)"
                                         : " (videoio backend missing)"));
  }
}

VideoRecorder::~VideoRecorder() {
  if (!closed_) {
    writer_.Release();
    std::remove(tmp_.c_str());
  }
}

void VideoRecorder::OnFrame(const FrameInfo& info) {
  if (info.time_s < t0_s_ || info.time_s > t1_s_) return;
  cv::Mat img;
  if (!schematic_ && info.frame && !info.frame->empty()) {
    img = info.frame->clone();
  } else if (schematic_) {
    img = background_.clone();
    for (int i = 0; i < kNumRobots; ++i) {
      const RobotState& r = info.truth->robots[i];
      if (!r.active) continue;
      DrawRobot(img, field_, view_, robot_, RobotAt(i), r.pose);
      const cv::Point2d t = view_.ToPixel(field_, {info.targets[i].x, info.targets[i].y});
      cv::drawMarker(img, t, cv::Scalar(0, 255, 0), cv::MARKER_TILTED_CROSS, 8, 1);
      if (info.phases[i]) {
        const cv::Point2d p = view_.ToPixel(field_, {r.pose.x, r.pose.y});
        cv::putText(img, info.phases[i], p + cv::Point2d(10, -10), cv::FONT_HERSHEY_SIMPLEX, 0.35,
                    cv::Scalar(200, 255, 200), 1, cv::LINE_AA);
      }
    }
    const double r_px = ball_.radius_m * view_.px_per_m;
    cv::circle(img, view_.ToPixel(field_, info.truth->ball.pos),
               static_cast<int>(std::lround(r_px)), cv::Scalar(0, 140, 255), -1, cv::LINE_AA);
    cv::circle(img, view_.ToPixel(field_, info.ball_predicted), 3, cv::Scalar(255, 0, 255), -1,
               cv::LINE_AA);
  } else {
    img = cv::Mat(size_, CV_8UC3, cv::Scalar(0, 0, 0));  // dropped frame: black
  }
  char buf[96];
  std::snprintf(buf, sizeof buf, "t=%.2fs  yellow %d : %d blue", info.time_s,
                info.truth->score.yellow, info.truth->score.blue);
  cv::putText(img, buf, {8, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 1,
              cv::LINE_AA);
  if (img.size() != size_) cv::resize(img, img, size_);
  writer_.Write(img);
  ++frames_;
}

void VideoRecorder::Close() {
  if (closed_) return;
  writer_.Release();
  closed_ = true;
  io::CommitTemp(tmp_, path_);
}

RawVideoRecorder::RawVideoRecorder(const std::string& path, cv::Size size, RawCodec codec,
                                   double fps)
    : path_(path), size_(size) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext != ".avi" && ext != ".mkv") {
    throw io::ConfigError(path + ": --record-raw needs a .avi or .mkv file name");
  }
  if (size.area() == 0) throw io::ConfigError(path + ": --record-raw needs --mode vision");
  const int fourcc = codec == RawCodec::kHuffyuv ? codec::Fourcc('H', 'F', 'Y', 'U')
                     : codec == RawCodec::kFfv1  ? codec::Fourcc('F', 'F', 'V', '1')
                                                 : codec::Fourcc('M', 'J', 'P', 'G');
  tmp_ = io::TempPathFor(path);  // after the checks: a refusal leaves no temporary
  try {
    writer_.Open(tmp_, fourcc, fps, size_, true, codec::Backend::kFfmpeg);
  } catch (const codec::Error& e) {
    std::remove(tmp_.c_str());
    throw io::ConfigError(path + ": cannot open the video writer: " + e.reason());
  }
  if (!writer_.IsOpened()) {
    std::remove(tmp_.c_str());
    throw io::ConfigError(path + ": this OpenCV build cannot write " + ChoiceName(codec) + " in " +
                          ext + " (no ffmpeg videoio backend?)");
  }
}

RawVideoRecorder::~RawVideoRecorder() {
  if (!closed_) {
    writer_.Release();
    std::remove(tmp_.c_str());
  }
}

void RawVideoRecorder::OnFrame(const FrameInfo& info) {
  if (info.raw_frame && !info.raw_frame->empty()) {
    writer_.Write(*info.raw_frame);
  } else {
    writer_.Write(cv::Mat(size_, CV_8UC3, cv::Scalar(0, 0, 0)));  // dropped: black
  }
  ++frames_;
}

void RawVideoRecorder::Close() {
  if (closed_) return;
  writer_.Release();
  closed_ = true;
  io::CommitTemp(tmp_, path_);
}

}  // namespace sb::report
