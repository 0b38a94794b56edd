#include "match/result.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/stats.h"

namespace sb::match {

ErrorStats Summarize(const std::vector<double>& samples) {
  ErrorStats s;
  s.n = static_cast<int>(samples.size());
  if (samples.empty()) return s;
  double ss = 0.0;
  for (double v : samples) {
    ss += v * v;
    s.max = std::max(s.max, v);
  }
  s.rmse = std::sqrt(ss / s.n);
  s.p95 = Quantile(samples, 0.95);
  return s;
}

std::vector<std::string> PlausibilityWarnings(const MatchResult& r) {
  const VisionMetrics& v = r.vision;
  if (r.mode != Mode::kVision) return {};
  if (v.ball_found_rate >= kMinBallFoundRate && v.robot_found_rate >= kMinRobotFoundRate) return {};
  char line[320];
  std::snprintf(line, sizeof line,
                "implausible vision: ball found in %.1f %% of frames (expected >= %.0f %%), robots "
                "in %.1f %% (>= %.0f %%); a camera tilt, height or light level the colour table "
                "and calibration do not cover?",
                100.0 * v.ball_found_rate, 100.0 * kMinBallFoundRate, 100.0 * v.robot_found_rate,
                100.0 * kMinRobotFoundRate);
  return {line};
}

}  // namespace sb::match
