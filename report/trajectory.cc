#include "report/trajectory.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "io/files.h"

namespace sb::report {
namespace {

const cv::Scalar kCarpet(25, 25, 25);
const cv::Scalar kLine(235, 235, 235);
const cv::Scalar kWall(120, 120, 120);
const cv::Scalar kBall(0, 140, 255);
const cv::Scalar kPredicted(255, 0, 255);
// Orbit colours per robot (BGR): yellows for yellow, blues for blue.
const cv::Scalar kOrbit[kNumRobots] = {{0, 230, 255}, {0, 170, 230},  {120, 255, 255},
                                       {255, 80, 0},  {255, 190, 60}, {255, 120, 160}};

cv::Point P(const cv::Point2d& p) {
  return {static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))};
}

}  // namespace

void TrajectoryRecorder::OnFrame(const FrameInfo& info) {
  if (info.time_s < t0_ || info.time_s > t1_) return;
  TrajectorySample s;
  s.time_s = info.time_s;
  s.ball = info.truth->ball.pos;
  s.ball_predicted = info.ball_predicted;
  s.ball_measured = info.ball_measured;
  for (int i = 0; i < kNumRobots; ++i) {
    s.robots[i] = info.truth->robots[i].pose;
    s.active[i] = info.truth->robots[i].active;
    s.targets[i] = info.targets[i];
    s.phases[i] = info.phases[i];
  }
  s.score_yellow = info.truth->score.yellow;
  s.score_blue = info.truth->score.blue;
  samples_.push_back(s);
}

void TrajectoryRecorder::OnGoal(double time_s, TeamColor scorer, Vec2 ball) {
  if (time_s >= t0_ && time_s <= t1_) goals_.emplace_back(time_s, scorer, ball);
}

void TrajectoryRecorder::OnRestart(double /*time_s*/, bool /*kickoff*/) {
  breaks_.push_back(samples_.size());
}

void WriteTrajectoryCsv(const std::string& path, const TrajectoryRecorder& rec) {
  std::ostringstream o;
  o << "time_s,ball_x,ball_y,pred_x,pred_y,meas_x,meas_y,score_yellow,score_blue";
  for (int i = 0; i < kNumRobots; ++i) {
    const std::string n = std::string(TeamName(RobotAt(i).team)) + std::to_string(RobotAt(i).id);
    o << "," << n << "_x," << n << "_y," << n << "_theta," << n << "_target_x," << n << "_target_y,"
      << n << "_phase";
  }
  o << "\n";
  char buf[64];
  auto num = [&](double v) {
    std::snprintf(buf, sizeof buf, "%.6f", v);
    return std::string(buf);
  };
  for (const auto& s : rec.samples()) {
    o << num(s.time_s) << "," << num(s.ball.x) << "," << num(s.ball.y) << ","
      << num(s.ball_predicted.x) << "," << num(s.ball_predicted.y) << ","
      << (s.ball_measured ? num(s.ball_measured->x) : "") << ","
      << (s.ball_measured ? num(s.ball_measured->y) : "") << "," << s.score_yellow << ","
      << s.score_blue;
    for (int i = 0; i < kNumRobots; ++i) {
      if (!s.active[i]) {
        o << ",,,,,,";
        continue;
      }
      o << "," << num(s.robots[i].x) << "," << num(s.robots[i].y) << "," << num(s.robots[i].theta)
        << "," << num(s.targets[i].x) << "," << num(s.targets[i].y) << ","
        << (s.phases[i] ? s.phases[i] : "");
    }
    o << "\n";
  }
  io::WriteFileAtomic(path, o.str());
}

cv::Size FieldView::ImageSize(const FieldGeometry& f) const {
  const double w = f.length_m + 2.0 * (f.goal_depth_m + margin_m);
  const double h = f.width_m + 2.0 * margin_m;
  return {static_cast<int>(std::lround(w * px_per_m)), static_cast<int>(std::lround(h * px_per_m))};
}

cv::Point2d FieldView::ToPixel(const FieldGeometry& f, Vec2 p) const {
  const double ox = f.HalfLength() + f.goal_depth_m + margin_m;
  const double oy = f.HalfWidth() + margin_m;
  return {(p.x + ox) * px_per_m, (oy - p.y) * px_per_m};
}

cv::Mat DrawField(const FieldGeometry& f, const FieldView& view) {
  cv::Mat img(view.ImageSize(f), CV_8UC3, cv::Scalar(60, 60, 60));
  auto px = [&](double x, double y) { return P(view.ToPixel(f, {x, y})); };
  const double hl = f.HalfLength(), hw = f.HalfWidth(), hg = f.HalfGoal(), c = f.corner_m;
  // Carpet: the field polygon with its corner triangles cut off, plus both goals.
  std::vector<cv::Point> field = {px(-hl + c, hw),
                                  px(hl - c, hw),
                                  px(hl, hw - c),
                                  px(hl, hg),
                                  px(hl + f.goal_depth_m, hg),
                                  px(hl + f.goal_depth_m, -hg),
                                  px(hl, -hg),
                                  px(hl, -hw + c),
                                  px(hl - c, -hw),
                                  px(-hl + c, -hw),
                                  px(-hl, -hw + c),
                                  px(-hl, -hg),
                                  px(-hl - f.goal_depth_m, -hg),
                                  px(-hl - f.goal_depth_m, hg),
                                  px(-hl, hg),
                                  px(-hl, hw - c)};
  cv::fillPoly(img, std::vector<std::vector<cv::Point>>{field}, kCarpet, cv::LINE_AA);
  cv::polylines(img, field, true, kWall, 3, cv::LINE_AA);
  const int lw = std::max(1, static_cast<int>(std::lround(f.line_width_m * view.px_per_m)));
  cv::line(img, px(0, hw), px(0, -hw), kLine, lw, cv::LINE_AA);
  cv::line(img, px(hl, hg), px(hl, -hg), kLine, lw, cv::LINE_AA);
  cv::line(img, px(-hl, hg), px(-hl, -hg), kLine, lw, cv::LINE_AA);
  cv::circle(img, px(0, 0), static_cast<int>(std::lround(f.center_circle_radius_m * view.px_per_m)),
             kLine, lw, cv::LINE_AA);
  const double ad = f.goal_area_depth_m, aw = 0.5 * f.goal_area_width_m;
  for (int s : {-1, 1}) {
    const std::vector<cv::Point> area = {px(s * hl, aw), px(s * (hl - ad), aw),
                                         px(s * (hl - ad), -aw), px(s * hl, -aw)};
    cv::polylines(img, area, false, kLine, lw, cv::LINE_AA);
  }
  for (const Vec2& m : f.FreeBallMarks()) {
    cv::drawMarker(img, px(m.x, m.y), kLine, cv::MARKER_CROSS, 8, 1, cv::LINE_AA);
  }
  return img;
}

void DrawRobot(cv::Mat& img, const FieldGeometry& f, const FieldView& view,
               const RobotParams& robot, RobotId id, const Pose2& pose) {
  const double h = 0.5 * robot.size_m, c = std::cos(pose.theta), s = std::sin(pose.theta);
  std::vector<cv::Point> body;
  for (const auto& [dx, dy] : {std::pair{h, h}, {-h, h}, {-h, -h}, {h, -h}}) {
    body.push_back(P(view.ToPixel(f, {pose.x + c * dx - s * dy, pose.y + s * dx + c * dy})));
  }
  const cv::Scalar team =
      id.team == TeamColor::kYellow ? cv::Scalar(0, 230, 255) : cv::Scalar(255, 60, 0);
  cv::fillPoly(img, std::vector<std::vector<cv::Point>>{body}, cv::Scalar(10, 10, 10), cv::LINE_AA);
  cv::polylines(img, body, true, team, 2, cv::LINE_AA);
  const cv::Point centre = P(view.ToPixel(f, {pose.x, pose.y}));
  const cv::Point nose = P(view.ToPixel(f, {pose.x + c * h, pose.y + s * h}));
  cv::line(img, centre, nose, team, 2, cv::LINE_AA);
  cv::putText(img, std::to_string(id.id), centre + cv::Point(-4, 5), cv::FONT_HERSHEY_SIMPLEX, 0.4,
              cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

cv::Mat DrawOrbitPlot(const TrajectoryRecorder& rec, const FieldGeometry& f,
                      const RobotParams& robot, const BallParams& ball, const std::string& title,
                      double t0, double t1) {
  const FieldView view;
  cv::Mat img = DrawField(f, view);
  std::vector<TrajectorySample> samples;
  std::vector<std::size_t> cuts = {0};
  {
    std::size_t b = 0;
    const auto& all = rec.samples();
    for (std::size_t j = 0; j < all.size(); ++j) {
      bool cut = false;
      while (b < rec.breaks().size() && rec.breaks()[b] <= j) ++b, cut = true;
      if (all[j].time_s < t0 || all[j].time_s > t1) continue;
      if (cut && !samples.empty()) cuts.push_back(samples.size());
      samples.push_back(all[j]);
    }
  }
  cuts.push_back(samples.size());
  auto px = [&](Vec2 p) { return P(view.ToPixel(f, p)); };
  // Segments between restarts, so teleports are not drawn as lines.
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const std::size_t a = cuts[k], b = cuts[k + 1];
    if (b <= a + 1) continue;
    for (int i = 0; i < kNumRobots; ++i) {
      std::vector<cv::Point> line;
      for (std::size_t j = a; j < b; ++j) {
        if (samples[j].active[i])
          line.push_back(px({samples[j].robots[i].x, samples[j].robots[i].y}));
      }
      if (line.size() > 1) cv::polylines(img, line, false, kOrbit[i], 1, cv::LINE_AA);
    }
    std::vector<cv::Point> ball;
    for (std::size_t j = a; j < b; ++j) ball.push_back(px(samples[j].ball));
    cv::polylines(img, ball, false, kBall, 2, cv::LINE_AA);
  }
  // Predicted ball points (every third frame keeps the picture readable).
  for (std::size_t j = 0; j < samples.size(); j += 3) {
    cv::circle(img, px(samples[j].ball_predicted), 2, kPredicted, -1, cv::LINE_AA);
  }
  // Final poses.
  if (!samples.empty()) {
    const auto& last = samples.back();
    for (int i = 0; i < kNumRobots; ++i) {
      if (last.active[i]) DrawRobot(img, f, view, robot, RobotAt(i), last.robots[i]);
    }
    cv::circle(img, px(last.ball),
               std::max(2, static_cast<int>(std::lround(ball.radius_m * view.px_per_m))), kBall, -1,
               cv::LINE_AA);
  }
  int n = 0;
  for (const auto& [t, team, ball] : rec.goals()) {
    if (t < t0 || t > t1) continue;
    const cv::Scalar col =
        team == TeamColor::kYellow ? cv::Scalar(0, 230, 255) : cv::Scalar(255, 80, 0);
    cv::drawMarker(img, px(ball), cv::Scalar(0, 0, 255), cv::MARKER_STAR, 22, 2, cv::LINE_AA);
    char buf[64];
    std::snprintf(buf, sizeof buf, "G%d %s %.1fs", ++n, TeamName(team), t);
    // Labels go on the side of the marker facing the pitch, so they stay in the picture.
    const int dx = px(ball).x > img.cols / 2 ? -120 : 12;
    cv::putText(img, buf, px(ball) + cv::Point(dx, -8 - 14 * ((n - 1) % 3)),
                cv::FONT_HERSHEY_SIMPLEX, 0.45, col, 1, cv::LINE_AA);
  }
  // Title and legend.
  cv::putText(img, title, {10, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(255, 255, 255), 1,
              cv::LINE_AA);
  const int y0 = img.rows - 12;
  int x = 10;
  auto legend = [&](const cv::Scalar& col, const std::string& text) {
    cv::line(img, {x, y0 - 4}, {x + 18, y0 - 4}, col, 2, cv::LINE_AA);
    cv::putText(img, text, {x + 22, y0}, cv::FONT_HERSHEY_SIMPLEX, 0.42, cv::Scalar(230, 230, 230),
                1, cv::LINE_AA);
    x += 30 + 8 * static_cast<int>(text.size());
  };
  legend(kOrbit[0], "yellow robots");
  legend(kOrbit[3], "blue robots");
  legend(kBall, "ball");
  legend(kPredicted, "predicted ball");
  cv::drawMarker(img, {x + 6, y0 - 4}, cv::Scalar(0, 0, 255), cv::MARKER_STAR, 12, 2);
  cv::putText(img, "goal", {x + 16, y0}, cv::FONT_HERSHEY_SIMPLEX, 0.42, cv::Scalar(230, 230, 230),
              1, cv::LINE_AA);
  return img;
}

}  // namespace sb::report
