#include "report/video.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <opencv2/imgproc.hpp>

#include "io/files.h"
#include "report/labels.h"

namespace sb::report {
namespace {

// The tag's cells: two rows of six, the second the first's complement.
constexpr int kTagCell = 8, kTagCols = 6;
constexpr bool kTagBits[kTagCols] = {true, false, true, true, false, true};

cv::Point TagOrigin(cv::Size s) { return {(s.width - 80) & ~15, (s.height - 32) & ~15}; }

const cv::Scalar kWindowCyan(255, 255, 0), kTarget(0, 255, 0), kPredictedBall(255, 0, 255);
const cv::Scalar kYellowTeam(0, 230, 255), kBlueTeam(255, 60, 0), kPanel(35, 35, 35);

cv::Point Round(const cv::Point2d& p) {
  return {static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))};
}

}  // namespace

void DrawOverlayTag(cv::Mat& img) {
  const cv::Point o = TagOrigin(img.size());
  cv::rectangle(img, cv::Rect(o.x - 8, o.y - 8, kTagCols * kTagCell + 16, 2 * kTagCell + 16),
                cv::Scalar(128, 128, 128), cv::FILLED);
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < kTagCols; ++c) {
      const bool white = kTagBits[c] != (r == 1);
      cv::rectangle(img, cv::Rect(o.x + c * kTagCell, o.y + r * kTagCell, kTagCell, kTagCell),
                    white ? cv::Scalar(255, 255, 255) : cv::Scalar(0, 0, 0), cv::FILLED);
    }
  }
}

bool HasOverlayTag(const cv::Mat& img) {
  if (img.empty() || img.type() != CV_8UC3 || img.cols < 96 || img.rows < 48) return false;
  const cv::Point o = TagOrigin(img.size());
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < kTagCols; ++c) {
      // The cell's middle: MJPG may smear the edges a little.
      const cv::Scalar m =
          cv::mean(img(cv::Rect(o.x + c * kTagCell + 2, o.y + r * kTagCell + 2, 4, 4)));
      const double grey = (m[0] + m[1] + m[2]) / 3.0;
      const bool white = kTagBits[c] != (r == 1);
      if (white ? grey < 200.0 : grey > 55.0) return false;
    }
  }
  return true;
}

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
  const cv::Size video_size(size_.width + kLegendWidth, size_.height);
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
    writer_.Open(tmp_, fourcc, fps, video_size, true);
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

bool VideoRecorder::WantsFrameAt(double time_s) const {
  for (const auto& [t0, t1] : ranges_) {
    if (time_s >= t0 && time_s <= t1) return true;
  }
  return false;
}

void VideoRecorder::OnFrame(const FrameInfo& info) {
  if (!WantsFrameAt(info.time_s)) return;
  cv::Mat out(size_.height, size_.width + kLegendWidth, CV_8UC3, kPanel);
  cv::Mat img = out(cv::Rect(0, 0, size_.width, size_.height));
  TextLayer labels(cv::Rect(0, 0, size_.width, size_.height));
  // Anchors of the robots' labels (image pixels), what each says and its team.
  std::array<std::optional<cv::Point>, kNumRobots> anchor{};
  const bool camera = !schematic_ && info.frame && !info.frame->empty();
  std::optional<cv::Point> predicted;
  std::array<std::optional<cv::Point>, kNumRobots> target{};
  if (camera) {
    if (info.frame->size() == size_) {
      info.frame->copyTo(img);
    } else {
      cv::resize(*info.frame, img, size_);
    }
    if (info.pixels.ball_predicted) predicted = Round(*info.pixels.ball_predicted);
    for (int i = 0; i < kNumRobots; ++i) {
      if (info.pixels.targets[i]) target[i] = Round(*info.pixels.targets[i]);
      if (info.pixels.robots[i]) anchor[i] = Round(*info.pixels.robots[i]);
    }
  } else if (schematic_) {
    background_.copyTo(img);
    for (int i = 0; i < kNumRobots; ++i) {
      const RobotState& r = info.truth->robots[i];
      if (!r.active) continue;
      DrawRobot(img, field_, view_, robot_, RobotAt(i), r.pose);
      target[i] = Round(view_.ToPixel(field_, {info.targets[i].x, info.targets[i].y}));
      anchor[i] = Round(view_.ToPixel(field_, {r.pose.x, r.pose.y}));
    }
    const double r_px = ball_.radius_m * view_.px_per_m;
    cv::circle(img, view_.ToPixel(field_, info.truth->ball.pos),
               static_cast<int>(std::lround(r_px)), cv::Scalar(0, 140, 255), -1, cv::LINE_AA);
    predicted = Round(view_.ToPixel(field_, info.ball_predicted));
  }  // else a dropped frame: black
  for (int i = 0; i < kNumRobots; ++i) {
    if (target[i]) cv::drawMarker(img, *target[i], kTarget, cv::MARKER_TILTED_CROSS, 8, 1);
  }
  if (predicted) cv::circle(img, *predicted, 4, kPredictedBall, 1, cv::LINE_AA);
  // Labels beside the robots, never on them nor on one another.
  const int keep = std::max(8, static_cast<int>(0.5 * robot_.size_m * view_.px_per_m));
  for (const auto& a : anchor) {
    if (a) labels.Reserve(cv::Rect(a->x - keep, a->y - keep, 2 * keep, 2 * keep));
  }
  for (int i = 0; i < kNumRobots; ++i) {
    if (!anchor[i]) continue;
    const RobotId id = RobotAt(i);
    std::string text =
        std::string(1, id.team == TeamColor::kYellow ? 'Y' : 'B') + std::to_string(id.id);
    if (info.phases[i]) text += std::string(" ") + info.phases[i];
    TextStyle style;
    style.scale = 0.38;
    // A lighter blue than the marks: dark blue text is hard to read on the carpet.
    style.color = id.team == TeamColor::kYellow ? kYellowTeam : cv::Scalar(255, 150, 70);
    style.backdrop = cv::Scalar(20, 20, 20);
    labels.Near(img, text, *anchor[i], style);
  }

  // The legend strip.
  const int x0 = size_.width + 10;
  TextLayer legend(cv::Rect(size_.width, 0, kLegendWidth, size_.height));
  TextStyle head;
  head.scale = 0.5;
  head.color = cv::Scalar(255, 255, 255);
  char buf[96];
  std::snprintf(buf, sizeof buf, "t = %.2f s", info.time_s);
  legend.Fixed(out, buf, {x0, 22}, head);
  std::snprintf(buf, sizeof buf, "yellow %d : %d blue", info.truth->score.yellow,
                info.truth->score.blue);
  legend.Fixed(out, buf, {x0, 44}, head);
  TextStyle note;
  note.scale = 0.42;
  note.color = kWindowCyan;
  if (camera && info.pixels.ball_full_frame) legend.Fixed(out, "full-frame search", {x0, 66}, note);
  if (!camera && !schematic_) legend.Fixed(out, "frame dropped", {x0, 66}, note);
  TextStyle item;
  item.scale = 0.4;
  int y = 96;
  auto entry = [&](const std::string& text, auto&& swatch) {
    swatch(cv::Point(x0 + 10, y - 4));
    legend.Fixed(out, text, {x0 + 28, y}, item);
    y += 22;
  };
  if (!schematic_) {
    entry("ball window (eq. 3)", [&](cv::Point c) {
      cv::rectangle(out, cv::Rect(c.x - 8, c.y - 6, 16, 12), kWindowCyan, 1);
    });
    entry("ball found", [&](cv::Point c) {
      cv::circle(out, c, 5, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
      cv::drawMarker(out, c, cv::Scalar(255, 255, 255), cv::MARKER_CROSS, 6, 1);
    });
  } else {
    entry("ball (truth)",
          [&](cv::Point c) { cv::circle(out, c, 4, cv::Scalar(0, 140, 255), -1, cv::LINE_AA); });
  }
  entry("predicted ball",
        [&](cv::Point c) { cv::circle(out, c, 4, kPredictedBall, 1, cv::LINE_AA); });
  if (!schematic_) {
    entry("robot windows", [&](cv::Point c) {
      cv::rectangle(out, cv::Rect(c.x - 8, c.y - 6, 16, 12), cv::Scalar(128, 128, 128), 1);
    });
  }
  entry("yellow robot, heading", [&](cv::Point c) {
    cv::circle(out, c, 3, kYellowTeam, -1, cv::LINE_AA);
    cv::line(out, c, c + cv::Point(9, 0), kYellowTeam, 2, cv::LINE_AA);
  });
  entry("blue robot, heading", [&](cv::Point c) {
    cv::circle(out, c, 3, kBlueTeam, -1, cv::LINE_AA);
    cv::line(out, c, c + cv::Point(9, 0), kBlueTeam, 2, cv::LINE_AA);
  });
  entry("robot's target",
        [&](cv::Point c) { cv::drawMarker(out, c, kTarget, cv::MARKER_TILTED_CROSS, 8, 1); });
  TextStyle sample;
  sample.scale = 0.38;
  sample.color = kYellowTeam;
  sample.backdrop = cv::Scalar(20, 20, 20);
  legend.Fixed(out, "Y1 attack", {x0, y}, sample);
  y += 18;
  legend.Fixed(out, "id and skill phase", {x0 + 10, y}, item);
  y += 18;
  legend.Fixed(out, "(Y yellow, B blue)", {x0 + 10, y}, item);
  TextStyle small;
  small.scale = 0.35;
  small.color = cv::Scalar(160, 160, 160);
  legend.Fixed(out, "soccerbench overlay:", {x0, size_.height - 84}, small);
  legend.Fixed(out, "not for detect --video", {x0, size_.height - 70}, small);
  DrawOverlayTag(out);

  last_boxes_ = labels.boxes();
  last_boxes_.insert(last_boxes_.end(), legend.boxes().begin(), legend.boxes().end());
  writer_.Write(out);
  ++frames_;
}

void VideoRecorder::Close() {
  if (closed_) return;
  writer_.Release();
  closed_ = true;
  io::CommitTemp(tmp_, path_);
}

std::vector<std::pair<double, double>> GoalWindows(const std::vector<double>& goal_times_s,
                                                   double duration_s) {
  // A window of `len` seconds from `t0`, moved inside [0, duration].
  auto inside = [&](double t0, double len) {
    len = std::min(len, duration_s);
    t0 = std::clamp(t0, 0.0, duration_s - len);
    return std::pair<double, double>{t0, t0 + len};
  };
  const std::size_t n = goal_times_s.size();
  if (n == 0) return {inside(0.0, kGoalVideoS)};
  const double g1 = goal_times_s[0];
  if (n == 1) return {inside(g1 - 15.0, kGoalVideoS)};
  const double g2 = goal_times_s[1];
  if (g2 - g1 <= kGoalVideoS - 6.0)
    return {inside(0.5 * (g1 + g2) - 0.5 * kGoalVideoS, kGoalVideoS)};
  return {inside(g1 - 8.0, 0.5 * kGoalVideoS), inside(g2 - 8.0, 0.5 * kGoalVideoS)};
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
