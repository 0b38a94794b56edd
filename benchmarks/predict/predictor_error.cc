// Prediction error vs horizon for the ball predictors (plain main, not Google
// Benchmark): balls with random start positions and velocities roll in the
// simulator (robots off the pitch, referee off); the predictors see the ground
// truth + σ = 2 mm noise every 35 ms and are asked for the ball 0, 35, 100,
// 300 and 1000 ms ahead. Prints a markdown table, optionally draws a PNG, and
// exits 1 if the Kalman 35 ms RMS error exceeds --bound-mm (regression check).
//
//   predict_error [--runs N] [--truth sim|roll] [--png path] [--bound-mm B] [--seed S]

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/angle.h"
#include "common/rng.h"
#include "vision/predict/ball_filter.h"
#ifdef SB_HAVE_SIM
#include "sim/sim.h"
#endif

namespace sb::predict {
namespace {

constexpr int kPeriodMs = 35;
constexpr int kWarmupFrames = 10;  // 350 ms: errors count once the filters have settled
constexpr int kTrajectoryMs = 4000;
constexpr std::array<int, 5> kHorizonsMs = {0, 35, 100, 300, 1000};

struct Args {
  int runs = 200;
  std::string truth = "sim";
  std::string png;
  double bound_mm = 4.0;
  std::uint64_t seed = 2026;
};

struct Variant {
  std::string label;  // as printed
  std::string name;   // MakeBallPredictor name
  bool rolling_gh = false;
};

// Ball positions at every 1 ms tick from t = 0 to kTrajectoryMs.
using Trajectory = std::vector<Vec2>;

Trajectory RollTruth(const BallState& b0, const PredictorConfig& c) {
  Trajectory t;
  t.reserve(kTrajectoryMs + 1);
  for (int ms = 0; ms <= kTrajectoryMs; ++ms) {
    t.push_back(RollBall(b0, 1e-3 * ms, c.field, c.ball).pos);
  }
  return t;
}

#ifdef SB_HAVE_SIM
Trajectory SimTruth(const BallState& b0) {
  sim::SimConfig config;
  config.referee.enabled = false;  // no goals, kickoffs or free balls: just the ball
  sim::Sim s(config);
  WorldState w = s.state();
  for (RobotState& r : w.robots) r.active = false;
  w.ball = b0;
  w.tick = 0;
  s.SetState(w);
  Trajectory t;
  t.reserve(kTrajectoryMs + 1);
  t.push_back(s.state().ball.pos);
  const std::array<WheelCommand, kNumRobots> idle{};
  for (int ms = 1; ms <= kTrajectoryMs; ++ms) {
    s.Step(idle);
    t.push_back(s.state().ball.pos);
  }
  return t;
}
#endif

double Quantile(std::vector<double> e, double q) {
  if (e.empty()) return 0.0;
  std::sort(e.begin(), e.end());
  return e[static_cast<std::size_t>(std::lround(q * static_cast<double>(e.size() - 1)))];
}

double Rms(const std::vector<double>& e) {
  double s = 0.0;
  for (const double x : e) s += x * x;
  return e.empty() ? 0.0 : std::sqrt(s / static_cast<double>(e.size()));
}

struct Row {
  double median_mm = 0, rms_mm = 0, p95_mm = 0;
  std::size_t n = 0;
};

// Error vs horizon plot: categorical x (the horizons), log y (mm).
void DrawPlot(const std::string& path, const std::vector<Variant>& variants,
              const std::vector<std::array<Row, kHorizonsMs.size()>>& rows,
              const std::string& truth) {
  const int w = 900, h = 560, left = 90, right = 200, top = 50, bottom = 70;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  const double y_lo = std::log10(0.5), y_hi = std::log10(500.0);
  auto ypix = [&](double mm) {
    const double v = std::log10(std::clamp(mm, 0.5, 500.0));
    return static_cast<int>(top + (y_hi - v) / (y_hi - y_lo) * (h - top - bottom));
  };
  auto xpix = [&](std::size_t i) {
    return static_cast<int>(left + (static_cast<double>(i) + 0.5) * (w - left - right) /
                                       static_cast<double>(kHorizonsMs.size()));
  };
  const cv::Scalar grid(220, 220, 220), ink(40, 40, 40);
  for (const double mm : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0}) {
    const int y = ypix(mm);
    cv::line(img, {left, y}, {w - right, y}, grid, 1);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", mm);
    cv::putText(img, buf, {left - 45, y + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45, ink, 1, cv::LINE_AA);
  }
  cv::rectangle(img, {left, top}, {w - right, h - bottom}, ink, 1);
  for (std::size_t i = 0; i < kHorizonsMs.size(); ++i) {
    const std::string label = std::to_string(kHorizonsMs[i]) + " ms";
    cv::putText(img, label, {xpix(i) - 22, h - bottom + 22}, cv::FONT_HERSHEY_SIMPLEX, 0.5, ink, 1,
                cv::LINE_AA);
  }
  cv::putText(img, "prediction horizon", {left + 220, h - 18}, cv::FONT_HERSHEY_SIMPLEX, 0.55, ink,
              1, cv::LINE_AA);
  cv::putText(img, "error [mm], log scale", {10, top - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.5, ink, 1,
              cv::LINE_AA);
  cv::putText(img, "Ball prediction error vs horizon (truth: " + truth + ", noise 2 mm, T 35 ms)",
              {left + 40, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.55, ink, 1, cv::LINE_AA);
  const std::array<cv::Scalar, 3> colours = {cv::Scalar(40, 40, 220), cv::Scalar(30, 150, 30),
                                             cv::Scalar(200, 90, 20)};  // BGR
  for (std::size_t v = 0; v < variants.size(); ++v) {
    const cv::Scalar& c = colours[v % colours.size()];
    for (std::size_t i = 0; i < kHorizonsMs.size(); ++i) {
      const cv::Point p_rms(xpix(i), ypix(rows[v][i].rms_mm));
      const cv::Point p_95(xpix(i), ypix(rows[v][i].p95_mm));
      cv::circle(img, p_rms, 4, c, cv::FILLED, cv::LINE_AA);
      cv::circle(img, p_95, 3, c, 1, cv::LINE_AA);
      if (i + 1 < kHorizonsMs.size()) {
        cv::line(img, p_rms, {xpix(i + 1), ypix(rows[v][i + 1].rms_mm)}, c, 2, cv::LINE_AA);
        cv::line(img, p_95, {xpix(i + 1), ypix(rows[v][i + 1].p95_mm)}, c, 1, cv::LINE_AA);
      }
    }
    const int ly = top + 20 + 45 * static_cast<int>(v);
    cv::line(img, {w - right + 15, ly}, {w - right + 45, ly}, c, 2, cv::LINE_AA);
    cv::putText(img, variants[v].label, {w - right + 52, ly + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.5, c,
                1, cv::LINE_AA);
    cv::line(img, {w - right + 15, ly + 18}, {w - right + 45, ly + 18}, c, 1, cv::LINE_AA);
    cv::putText(img, "p95", {w - right + 52, ly + 23}, cv::FONT_HERSHEY_SIMPLEX, 0.45, c, 1,
                cv::LINE_AA);
  }
  cv::putText(img, "thick: RMS", {w - right + 15, h - bottom - 30}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
              ink, 1, cv::LINE_AA);
  cv::putText(img, "thin: 95th pct", {w - right + 15, h - bottom - 10}, cv::FONT_HERSHEY_SIMPLEX,
              0.45, ink, 1, cv::LINE_AA);
  if (!cv::imwrite(path, img))
    std::fprintf(stderr, "predict_error: cannot write %s\n", path.c_str());
}

int Main(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "predict_error: %s needs a value\n", k.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (k == "--runs") {
      a.runs = std::atoi(next().c_str());
    } else if (k == "--truth") {
      a.truth = next();
    } else if (k == "--png") {
      a.png = next();
    } else if (k == "--bound-mm") {
      a.bound_mm = std::atof(next().c_str());
    } else if (k == "--seed") {
      a.seed = std::strtoull(next().c_str(), nullptr, 10);
    } else {
      std::fprintf(stderr,
                   "usage: predict_error [--runs N] [--truth sim|roll] [--png path] "
                   "[--bound-mm B] [--seed S]\n");
      return 2;
    }
  }
#ifndef SB_HAVE_SIM
  if (a.truth == "sim") {
    std::fprintf(stderr, "predict_error: built without sim/, using --truth roll\n");
    a.truth = "roll";
  }
#endif
  if ((a.truth != "sim" && a.truth != "roll") || a.runs <= 0) {
    std::fprintf(stderr, "predict_error: bad --truth or --runs\n");
    return 2;
  }

  const PredictorConfig base;
  const std::vector<Variant> variants = {
      {"gh (paper)", "gh", false}, {"gh + rolling", "gh", true}, {"kalman", "kalman", false}};
  // errors[variant][horizon]
  std::vector<std::array<std::vector<double>, kHorizonsMs.size()>> errors(variants.size());
  const double hl = base.field.HalfLength() - 0.15, hw = base.field.HalfWidth() - 0.15;
  for (int run = 0; run < a.runs; ++run) {
    Rng rng(Derive(a.seed, static_cast<std::uint64_t>(run)));
    const double speed = Uniform(rng, 0.2, 2.5), dir = Uniform(rng, -kPi, kPi);
    const BallState b0{{Uniform(rng, -hl, hl), Uniform(rng, -hw, hw)},
                       {speed * std::cos(dir), speed * std::sin(dir)}};
    Trajectory truth;
#ifdef SB_HAVE_SIM
    if (a.truth == "sim") truth = SimTruth(b0);
#endif
    if (a.truth == "roll") truth = RollTruth(b0, base);
    // The same noisy measurements for every variant.
    std::vector<Vec2> z;
    for (int ms = 0; ms <= kTrajectoryMs; ms += kPeriodMs) {
      const double nx = Gaussian(rng), ny = Gaussian(rng);
      z.push_back({truth[ms].x + base.meas_sigma_m * nx, truth[ms].y + base.meas_sigma_m * ny});
    }
    for (std::size_t v = 0; v < variants.size(); ++v) {
      PredictorConfig c = base;
      c.gh_rolling_model = variants[v].rolling_gh;
      auto p = MakeBallPredictor(ParseChoice<PredictorKind>(variants[v].name, "predictor"), c);
      for (std::size_t k = 0; k < z.size(); ++k) {
        const int ms = static_cast<int>(k) * kPeriodMs;
        p->Update(z[k], 1e-3 * ms);
        if (static_cast<int>(k) < kWarmupFrames) continue;
        for (std::size_t hi = 0; hi < kHorizonsMs.size(); ++hi) {
          const int at = ms + kHorizonsMs[hi];
          if (at > kTrajectoryMs) continue;
          errors[v][hi].push_back(Norm(p->PredictAt(1e-3 * at).pos - truth[at]));
        }
      }
    }
  }

  std::vector<std::array<Row, kHorizonsMs.size()>> rows(variants.size());
  std::printf(
      "truth: %s, %d runs, speed 0.2-2.5 m/s, noise %.1f mm, T %d ms, warm-up %d frames\n\n",
      a.truth.c_str(), a.runs, 1e3 * base.meas_sigma_m, kPeriodMs, kWarmupFrames);
  std::printf("| filter | horizon | median (mm) | RMS (mm) | p95 (mm) | samples |\n");
  std::printf("|---|---:|---:|---:|---:|---:|\n");
  for (std::size_t v = 0; v < variants.size(); ++v) {
    for (std::size_t hi = 0; hi < kHorizonsMs.size(); ++hi) {
      const auto& e = errors[v][hi];
      Row& r = rows[v][hi];
      r = {1e3 * Quantile(e, 0.5), 1e3 * Rms(e), 1e3 * Quantile(e, 0.95), e.size()};
      std::printf("| %s | %d ms | %.2f | %.2f | %.2f | %zu |\n", variants[v].label.c_str(),
                  kHorizonsMs[hi], r.median_mm, r.rms_mm, r.p95_mm, r.n);
    }
  }
  if (!a.png.empty()) DrawPlot(a.png, variants, rows, a.truth);
  const double kalman_35 = rows[2][1].rms_mm;
  if (kalman_35 > a.bound_mm) {
    std::printf("\nREGRESSION: kalman 35 ms RMS %.2f mm > bound %.2f mm\n", kalman_35, a.bound_mm);
    return 1;
  }
  std::printf("\nok: kalman 35 ms RMS %.2f mm <= bound %.2f mm\n", kalman_35, a.bound_mm);
  return 0;
}

}  // namespace
}  // namespace sb::predict

int main(int argc, char** argv) { return sb::predict::Main(argc, argv); }
