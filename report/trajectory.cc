#include "report/trajectory.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "io/files.h"
#include "report/labels.h"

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
               const RobotParams& robot, RobotId id, const Pose2& pose, TextLayer* text) {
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
  TextStyle style;
  style.scale = 0.4;
  style.color = cv::Scalar(255, 255, 255);
  if (text) {
    text->At(img, std::to_string(id.id), centre + cv::Point(-4, 5), style);
  } else {
    cv::putText(img, std::to_string(id.id), centre + cv::Point(-4, 5), cv::FONT_HERSHEY_SIMPLEX,
                style.scale, style.color, 1, cv::LINE_AA);
  }
}

namespace {

const cv::Scalar kGoalStar(0, 0, 255);
constexpr double kGoalSlackS = 1e-4;  // below a tick: a goal belongs to the window it ends

cv::Scalar TeamText(TeamColor team) {
  return team == TeamColor::kYellow ? cv::Scalar(0, 230, 255) : cv::Scalar(255, 140, 40);
}

std::string Format(const char* fmt, double a) {
  char buf[96];
  std::snprintf(buf, sizeof buf, fmt, a);
  return buf;
}

// The samples in [t0, t1], cut into segments at restarts (no line across a teleport).
struct Window {
  std::vector<TrajectorySample> samples;
  std::vector<std::size_t> cuts;  // segment k is [cuts[k], cuts[k + 1])
};

Window Select(const TrajectoryRecorder& rec, double t0, double t1) {
  Window w;
  w.cuts = {0};
  std::size_t b = 0;
  const auto& all = rec.samples();
  for (std::size_t j = 0; j < all.size(); ++j) {
    bool cut = false;
    while (b < rec.breaks().size() && rec.breaks()[b] <= j) ++b, cut = true;
    if (all[j].time_s < t0 || all[j].time_s > t1) continue;
    if (cut && !w.samples.empty()) w.cuts.push_back(w.samples.size());
    w.samples.push_back(all[j]);
  }
  w.cuts.push_back(w.samples.size());
  return w;
}

// Orbits, the ball's path (older parts darker when `fade`), predicted ball points,
// the last poses and the goals of [t0, t1], labelled "G<n> <t> s" beside their star.
void DrawOrbits(cv::Mat& img, const TrajectoryRecorder& rec, const FieldGeometry& f,
                const FieldView& view, const RobotParams& robot, const BallParams& ball, double t0,
                double t1, bool fade, TextLayer& text, double label_scale) {
  const Window win = Select(rec, t0, t1);
  const std::vector<TrajectorySample>& samples = win.samples;
  auto px = [&](Vec2 p) { return P(view.ToPixel(f, p)); };
  const int thin = 1, thick = view.px_per_m >= 400 ? 2 : 1;
  const double first = samples.empty() ? 0.0 : samples.front().time_s;
  const double span = samples.empty() ? 1.0 : std::max(1e-9, samples.back().time_s - first);
  for (std::size_t k = 0; k + 1 < win.cuts.size(); ++k) {
    const std::size_t a = win.cuts[k], b = win.cuts[k + 1];
    if (b <= a + 1) continue;
    for (int i = 0; i < kNumRobots; ++i) {
      std::vector<cv::Point> line;
      for (std::size_t j = a; j < b; ++j) {
        if (samples[j].active[i])
          line.push_back(px({samples[j].robots[i].x, samples[j].robots[i].y}));
      }
      if (line.size() > 1) cv::polylines(img, line, false, kOrbit[i], thin, cv::LINE_AA);
    }
    for (std::size_t j = a + 1; j < b; ++j) {
      // Fading: the ball's path brightens towards the end of the window.
      const double u = fade ? 0.25 + 0.75 * (samples[j].time_s - first) / span : 1.0;
      cv::line(img, px(samples[j - 1].ball), px(samples[j].ball), kBall * u, thick + 1,
               cv::LINE_AA);
    }
  }
  // Predicted ball points (every third frame keeps the picture readable).
  for (std::size_t j = 0; j < samples.size(); j += 3) {
    cv::circle(img, px(samples[j].ball_predicted), thick, kPredicted, -1, cv::LINE_AA);
  }
  if (!samples.empty()) {
    const auto& last = samples.back();
    for (int i = 0; i < kNumRobots; ++i) {
      if (last.active[i]) DrawRobot(img, f, view, robot, RobotAt(i), last.robots[i], &text);
    }
    cv::circle(img, px(last.ball),
               std::max(2, static_cast<int>(std::lround(ball.radius_m * view.px_per_m))), kBall, -1,
               cv::LINE_AA);
  }
  int n = 0;
  for (const auto& [t, team, at] : rec.goals()) {
    ++n;
    if (t < t0 || t > t1 + kGoalSlackS) continue;
    cv::drawMarker(img, px(at), kGoalStar, cv::MARKER_STAR, 22 * thick / 2 + 6, thick, cv::LINE_AA);
    TextStyle style;
    style.scale = label_scale;
    style.color = TeamText(team);
    style.backdrop = cv::Scalar(40, 40, 40);
    text.Near(img, "G" + std::to_string(n) + Format(" %.1fs", t), px(at), style);
  }
}

struct Legend {
  cv::Scalar colour;
  std::string text;
  bool star = false;
};

// The legend entries in one row from `x` at baseline `y`.
void DrawLegend(cv::Mat& img, TextLayer& text, int x, int y, const std::vector<Legend>& items) {
  TextStyle style;
  style.scale = 0.42;
  for (const Legend& l : items) {
    if (l.star) {
      cv::drawMarker(img, {x + 8, y - 4}, l.colour, cv::MARKER_STAR, 12, 2);
    } else {
      cv::line(img, {x, y - 4}, {x + 18, y - 4}, l.colour, 2, cv::LINE_AA);
    }
    const cv::Rect box = text.Fixed(img, l.text, {x + 22, y}, style);
    x = box.x + box.width + 14;
  }
}

std::vector<Legend> OrbitLegend() {
  return {{kOrbit[0], "yellow robots"},
          {kOrbit[3], "blue robots"},
          {kBall, "ball"},
          {kPredicted, "predicted ball"},
          {kGoalStar, "goal", true}};
}

void Collect(const TextLayer& text, cv::Point offset, std::vector<cv::Rect>* out) {
  if (!out) return;
  for (cv::Rect r : text.boxes()) out->push_back(r + offset);
}

// The ball's share of the frames per 2.5 cm cell, as a heat map over the pitch.
cv::Mat DrawOccupancy(const TrajectoryRecorder& rec, const FieldGeometry& f, const FieldView& view,
                      TextLayer& text) {
  cv::Mat img = DrawField(f, view);
  const double cell = 0.025;
  const double x0 = -f.HalfLength() - f.goal_depth_m, y0 = -f.HalfWidth();
  const int nx = static_cast<int>(std::ceil((f.length_m + 2 * f.goal_depth_m) / cell));
  const int ny = static_cast<int>(std::ceil(f.width_m / cell));
  cv::Mat counts(ny, nx, CV_32F, cv::Scalar(0));
  for (const TrajectorySample& s : rec.samples()) {
    const int i = static_cast<int>(std::floor((s.ball.x - x0) / cell));
    const int j = static_cast<int>(std::floor((s.ball.y - y0) / cell));
    if (i >= 0 && i < nx && j >= 0 && j < ny) counts.at<float>(j, i) += 1.0f;
  }
  double hi = 0.0;
  cv::minMaxLoc(counts, nullptr, &hi);
  // Log scale: a ball parked at kickoff would otherwise hide everything else.
  cv::Mat level(ny, nx, CV_8U, cv::Scalar(0));
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const float c = counts.at<float>(j, i);
      if (c > 0) {
        level.at<std::uint8_t>(j, i) = static_cast<std::uint8_t>(
            std::lround(40.0 + 215.0 * std::log1p(c) / std::log1p(std::max(1.0, hi))));
      }
    }
  }
  cv::Mat colours;
  cv::applyColorMap(level, colours, cv::COLORMAP_INFERNO);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      if (counts.at<float>(j, i) <= 0) continue;
      const cv::Point a = P(view.ToPixel(f, {x0 + i * cell, y0 + (j + 1) * cell}));
      const cv::Point b = P(view.ToPixel(f, {x0 + (i + 1) * cell, y0 + j * cell}));
      const cv::Vec3b c = colours.at<cv::Vec3b>(j, i);
      cv::rectangle(img, cv::Rect(a, b), cv::Scalar(c[0], c[1], c[2]), cv::FILLED);
    }
  }
  int n = 0;
  for (const auto& [t, team, at] : rec.goals()) {
    const cv::Point p = P(view.ToPixel(f, at));
    cv::drawMarker(img, p, kGoalStar, cv::MARKER_STAR, 12, 1, cv::LINE_AA);
    TextStyle style;
    style.scale = 0.35;
    style.color = TeamText(team);
    style.backdrop = cv::Scalar(40, 40, 40);
    text.Near(img, "G" + std::to_string(++n), p, style);
  }
  // Colour bar in the top margin, right of the title.
  const int bar_x = img.cols - 150, bar_w = 80, bar_y = 10;
  for (int k = 0; k < bar_w; ++k) {
    const cv::Mat one(1, 1, CV_8U, cv::Scalar(40 + 215 * k / (bar_w - 1)));
    cv::Mat c;
    cv::applyColorMap(one, c, cv::COLORMAP_INFERNO);
    const cv::Vec3b v = c.at<cv::Vec3b>(0, 0);
    cv::line(img, {bar_x + k, bar_y}, {bar_x + k, bar_y + 10}, cv::Scalar(v[0], v[1], v[2]));
  }
  TextStyle small;
  small.scale = 0.35;
  const cv::Rect rare = TextBox("rare", {0, 0}, small);
  text.Fixed(img, "rare", {bar_x - rare.width - 4, bar_y + 10}, small);
  text.Fixed(img, "often", {bar_x + bar_w + 5, bar_y + 10}, small);
  return img;
}

}  // namespace

cv::Mat DrawOrbitPlot(const TrajectoryRecorder& rec, const FieldGeometry& f,
                      const RobotParams& robot, const BallParams& ball, const std::string& title,
                      double t0, double t1, std::vector<cv::Rect>* label_boxes) {
  const FieldView view;
  cv::Mat img = DrawField(f, view);
  TextLayer text(cv::Rect(0, 0, img.cols, img.rows));
  TextStyle title_style;
  title_style.scale = 0.6;
  title_style.color = cv::Scalar(255, 255, 255);
  text.Fixed(img, title, {10, 22}, title_style);
  DrawLegend(img, text, 10, img.rows - 12, OrbitLegend());
  DrawOrbits(img, rec, f, view, robot, ball, t0, t1, /*fade=*/false, text, 0.45);
  Collect(text, {0, 0}, label_boxes);
  return img;
}

cv::Mat DrawMatchPlot(const TrajectoryRecorder& rec, const FieldGeometry& f,
                      const RobotParams& robot, const BallParams& ball, const std::string& title,
                      std::vector<cv::Rect>* label_boxes) {
  FieldView view;
  view.px_per_m = 250.0;
  const cv::Size panel = view.ImageSize(f);
  // The windows: the build-up of each of the first kMaxGoalPanels goals.
  struct Panel {
    double t0, t1;
    std::string title;
    cv::Scalar colour;
  };
  std::vector<Panel> panels;
  const auto& goals = rec.goals();
  const double end = rec.samples().empty() ? 0.0 : rec.samples().back().time_s;
  const double begin = rec.samples().empty() ? 0.0 : rec.samples().front().time_s;
  int yellow = 0, blue = 0;
  double previous = begin;
  for (std::size_t g = 0; g < goals.size(); ++g) {
    const auto& [t, team, at] = goals[g];
    (team == TeamColor::kYellow ? yellow : blue) += 1;
    if (panels.size() < static_cast<std::size_t>(kMaxGoalPanels)) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "G%zu  %.1f s  %s scores  %d : %d", g + 1, t, TeamName(team),
                    yellow, blue);
      // Up to the frame before the goal: a frame at its very tick shows the kickoff.
      // From just after the previous goal, so its star belongs to its own panel only.
      panels.push_back({std::max(t - kGoalWindowS, previous + (g > 0 ? kGoalSlackS : 0.0)),
                        t - kGoalSlackS, buf, TeamText(team)});
    }
    previous = t;
  }
  if (panels.empty()) {
    const double t0 = std::max(begin, end - kGoalWindowS);
    panels.push_back(
        {t0, end, Format("no goal: the last %.0f s", end - t0), cv::Scalar(230, 230, 230)});
  }
  const int slots = static_cast<int>(panels.size()) + 1;
  const int cols = std::min(4, slots), rows = (slots + cols - 1) / cols;
  const int head = 34, foot = 30;
  cv::Mat img(head + rows * panel.height + foot, cols * panel.width, CV_8UC3,
              cv::Scalar(60, 60, 60));
  TextLayer text(cv::Rect(0, 0, img.cols, img.rows));
  TextStyle title_style;
  title_style.scale = 0.6;
  title_style.color = cv::Scalar(255, 255, 255);
  std::string full = title;
  if (goals.size() > panels.size() && !goals.empty()) {
    full += "   (the first " + std::to_string(panels.size()) + " of " +
            std::to_string(goals.size()) + " goals)";
  }
  text.Fixed(img, full, {10, 24}, title_style);
  DrawLegend(img, text, 10, img.rows - 10, OrbitLegend());
  TextStyle panel_title;
  panel_title.scale = 0.45;
  for (int k = 0; k < slots; ++k) {
    const cv::Point origin((k % cols) * panel.width, head + (k / cols) * panel.height);
    TextLayer local(cv::Rect(0, 0, panel.width, panel.height));
    cv::Mat p;
    if (k == 0) {
      p = DrawOccupancy(rec, f, view, local);
      local.Fixed(p, Format("ball occupancy, whole match (%.0f s)", end - begin), {8, 20},
                  panel_title);
    } else {
      const Panel& s = panels[k - 1];
      p = DrawField(f, view);
      TextStyle st = panel_title;
      st.color = s.colour;
      local.Fixed(p, s.title, {8, 20}, st);
      DrawOrbits(p, rec, f, view, robot, ball, s.t0, s.t1, /*fade=*/true, local, 0.35);
      local.Fixed(p, Format("from %.1f s", s.t0), {8, panel.height - 10}, panel_title);
    }
    cv::rectangle(p, cv::Rect(0, 0, p.cols, p.rows), cv::Scalar(90, 90, 90), 1);
    p.copyTo(img(cv::Rect(origin, panel)));
    Collect(local, origin, label_boxes);
  }
  Collect(text, {0, 0}, label_boxes);
  return img;
}

}  // namespace sb::report
