#include "vision/pipeline.h"

#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sb::vision {

void VisionConfig::Validate() const {
  colors.Validate();
  auto positive = [](double v, const char* name) {
    if (!(v > 0) || !std::isfinite(v)) {
      throw std::invalid_argument(std::string("vision.") + name + " must be positive and finite");
    }
  };
  positive(ball.radius_m, "ball.radius_m");
  positive(ball_vmax_mps, "ball_vmax_mps");
  positive(period_s, "period_s");
  positive(robot_vmax_mps, "robot_vmax_mps");
  positive(pair_tolerance_m, "pair_tolerance_m");
  positive(seed_step_fraction, "seed_step_fraction");
  positive(patch_seed_fraction, "patch_seed_fraction");
  positive(ball_max_area, "ball_max_area");
  positive(ball_occluded_area, "ball_occluded_area");
  if (!std::isfinite(ball_edge_offset_px))
    throw std::invalid_argument("vision.ball_edge_offset_px must be finite");
  positive(patch_max_area, "patch_max_area");
  if (!(exposure_s >= 0) || !std::isfinite(exposure_s)) {
    throw std::invalid_argument("vision.exposure_s must be >= 0");
  }
  if (!(ball_min_area >= 0) || !(ball_min_axis >= 0) || !(patch_min_area >= 0)) {
    throw std::invalid_argument("vision: minimum area/axis fractions must be >= 0");
  }
  for (const TeamColor t : {TeamColor::kYellow, TeamColor::kBlue}) {
    const RobotPattern& p = patterns[static_cast<size_t>(t)];
    const std::string field = std::string("vision.patterns.") + TeamName(t);
    try {
      p.Validate(pair_tolerance_m);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(field + "." + e.what());
    }
    for (const std::string& c : IdColors(p)) colors.Require(c, field + " (pattern " + p.name + ")");
    if (std::abs(p.ball_diameter_m - 2 * ball.radius_m) > 1e-9) {
      throw std::invalid_argument(field + ".ball_diameter_m: " + std::to_string(p.ball_diameter_m) +
                                  " differs from the ball searched for (" +
                                  std::to_string(2 * ball.radius_m) + ")");
    }
  }
}

namespace {

const VisionConfig& Validated(const VisionConfig& c) {
  c.Validate();
  return c;
}

cv::Scalar TeamBgr(TeamColor t) {
  return t == TeamColor::kYellow ? cv::Scalar(0, 230, 255) : cv::Scalar(255, 60, 0);
}

}  // namespace

VisionPipeline::VisionPipeline(const VisionConfig& config, Calibration calibration)
    : VisionPipeline(config, std::move(calibration),
                     std::make_shared<const ColorTable>(Validated(config).colors)) {}

VisionPipeline::VisionPipeline(const VisionConfig& config, Calibration calibration,
                               std::shared_ptr<const ColorTable> table)
    : config_(Validated(config)),
      calib_(std::move(calibration)),
      table_(std::move(table)),
      ball_(config_, calib_),
      robots_(config_, calib_) {
  if (!table_ || !(table_->classes() == config_.colors)) {
    throw std::invalid_argument("VisionPipeline: colour table built from other colour classes");
  }
  Reset();
}

void VisionPipeline::Reset() {
  last_ball_px_.reset();
  for (int i = 0; i < kNumRobots; ++i) {
    last_robots_[i] = RobotDetection{};
    last_robots_[i].id = RobotAt(i);
  }
}

namespace {

std::optional<cv::Point2d> Finite(std::optional<cv::Point2d> p) {
  if (p && !(std::isfinite(p->x) && std::isfinite(p->y))) p.reset();  // NaN: no prediction
  return p;
}

}  // namespace

std::optional<std::vector<cv::Rect>> VisionPipeline::PlannedWindows(
    std::optional<cv::Point2d> predicted_ball_px) const {
  predicted_ball_px = Finite(predicted_ball_px);
  const std::optional<cv::Point2d> centre = predicted_ball_px ? predicted_ball_px : last_ball_px_;
  if (!config_.use_windows || !centre) return std::nullopt;
  std::vector<cv::Rect> out{ball_.WindowAt(*centre)};
  for (const RobotDetection& r : last_robots_) {
    if (!r.found) return std::nullopt;
    out.push_back(robots_.WindowAt(r.pose, r.id.team));
  }
  return out;
}

Detections VisionPipeline::Process(const cv::Mat& bgr, double time_s,
                                   std::optional<cv::Point2d> predicted_ball_px,
                                   const TileMask* valid) {
  if (bgr.empty() || bgr.type() != CV_8UC3) {
    throw std::invalid_argument("VisionPipeline::Process: expected a non-empty 8-bit BGR image");
  }
  if (bgr.size() != calib_.image_size()) {
    throw std::invalid_argument("VisionPipeline::Process: image is " + std::to_string(bgr.cols) +
                                "x" + std::to_string(bgr.rows) + " but the calibration is for " +
                                std::to_string(calib_.image_size().width) + "x" +
                                std::to_string(calib_.image_size().height));
  }
  predicted_ball_px = Finite(predicted_ball_px);
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  Detections d;
  d.time_s = time_s;
  finder_.Begin(bgr, table_.get(), valid);
  const std::optional<cv::Point2d> centre = predicted_ball_px ? predicted_ball_px : last_ball_px_;
  d.ball = ball_.Detect(&finder_, centre);
  const auto t1 = Clock::now();
  d.robots = robots_.Detect(&finder_, last_robots_);
  const auto t2 = Clock::now();
  d.ball_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  d.elapsed_ms = std::chrono::duration<double, std::milli>(t2 - t0).count();
  if (finder_.incomplete()) {
    Detections none;
    none.time_s = time_s;
    none.incomplete = true;
    return none;
  }
  for (const RobotDetection& r : d.robots) d.robot_fallback = d.robot_fallback || r.fallback;
  if (d.ball.found) {
    last_ball_px_ = d.ball.px;
  } else {
    last_ball_px_.reset();
  }
  last_robots_ = d.robots;
  return d;
}

void VisionPipeline::DrawOverlay(cv::Mat& bgr, const Detections& d, bool text) const {
  const cv::Scalar cyan(255, 255, 0), white(255, 255, 255), grey(128, 128, 128);
  if (!d.ball.dynamic_window.empty()) cv::rectangle(bgr, d.ball.dynamic_window, cyan, 1);
  if (d.ball.fallback && text) {
    cv::putText(bgr, "full-frame search", {8, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cyan, 1);
  }
  if (d.ball.found) {
    const double r = ball_.RadiusPx(d.ball.px);
    cv::circle(bgr, d.ball.px, static_cast<int>(std::lround(r + 2)), white, 1, cv::LINE_AA);
    cv::drawMarker(bgr, d.ball.px, white, cv::MARKER_CROSS, 6, 1);
  }
  for (const RobotDetection& r : d.robots) {
    if (!r.window.empty()) cv::rectangle(bgr, r.window, grey, 1);
    if (!r.found) continue;
    const double len = 0.05;
    const double top = config_.patterns[static_cast<size_t>(r.id.team)].robot_height_m;
    const cv::Point2d tip = calib_.WorldToImage(
        {r.pose.x + len * std::cos(r.pose.theta), r.pose.y + len * std::sin(r.pose.theta), top});
    const cv::Scalar c = TeamBgr(r.id.team);
    cv::line(bgr, r.px, tip, c, 2, cv::LINE_AA);
    cv::circle(bgr, r.px, 3, c, -1, cv::LINE_AA);
    if (!text) continue;
    const std::string label =
        std::string(1, r.id.team == TeamColor::kYellow ? 'Y' : 'B') + std::to_string(r.id.id);
    cv::putText(bgr, label, r.px + cv::Point2d(10, -10), cv::FONT_HERSHEY_SIMPLEX, 0.45, white, 1);
  }
}

}  // namespace sb::vision
