#include "match/result.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "match/stats.h"

namespace sb::match {
namespace {

using json = nlohmann::ordered_json;

// Rounds to 1e-6 so the text is stable and short; the values themselves are deterministic.
double R(double v) { return std::isfinite(v) ? std::round(v * 1e6) / 1e6 : 0.0; }

json TeamJson(const TeamResult& t) {
  json j = {{"controller", t.controller},
            {"color", TeamName(t.color)},
            {"attack_sign", t.attack_sign},
            {"goals", t.goals},
            {"shots", t.shots},
            {"shots_on_target", t.shots_on_target},
            {"possession", R(t.possession)}};
  j["time_to_first_shot_s"] =
      t.time_to_first_shot_s ? json(R(*t.time_to_first_shot_s)) : json(nullptr);
  return j;
}

TeamResult TeamFrom(const json& j) {
  TeamResult t;
  t.controller = j.at("controller").get<std::string>();
  t.color = j.at("color").get<std::string>() == "blue" ? TeamColor::kBlue : TeamColor::kYellow;
  t.attack_sign = j.at("attack_sign").get<int>();
  t.goals = j.at("goals").get<int>();
  t.shots = j.at("shots").get<int>();
  t.shots_on_target = j.at("shots_on_target").get<int>();
  t.possession = j.at("possession").get<double>();
  const json& f = j.at("time_to_first_shot_s");
  if (!f.is_null()) t.time_to_first_shot_s = f.get<double>();
  return t;
}

}  // namespace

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

json ToJson(const MatchResult& r, bool timing) {
  json j;
  if (r.index >= 0) j["index"] = r.index;
  j["seed"] = r.seed;
  j["duration_s"] = R(r.duration_s);
  j["mode"] = ModeName(r.mode);
  j["swapped"] = r.swapped;
  j["home"] = TeamJson(r.home);
  j["away"] = TeamJson(r.away);
  j["frames"] = r.frames;
  j["kickoffs"] = r.kickoffs;
  j["free_balls"] = r.free_balls;
  json v = {{"ball_rmse_mm", R(r.vision.ball_mm.rmse)},
            {"ball_p95_mm", R(r.vision.ball_mm.p95)},
            {"ball_max_mm", R(r.vision.ball_mm.max)},
            {"ball_n", r.vision.ball_mm.n},
            {"robot_rmse_mm", R(r.vision.robot_mm.rmse)},
            {"robot_p95_mm", R(r.vision.robot_mm.p95)},
            {"robot_max_mm", R(r.vision.robot_mm.max)},
            {"robot_n", r.vision.robot_mm.n},
            {"heading_rmse_deg", R(r.vision.heading_deg.rmse)},
            {"heading_p95_deg", R(r.vision.heading_deg.p95)},
            {"heading_max_deg", R(r.vision.heading_deg.max)},
            {"ball_found_rate", R(r.vision.ball_found_rate)},
            {"window_hit_rate", R(r.vision.window_hit_rate)},
            {"frames_dropped", r.vision.frames_dropped}};
  j["vision"] = v;
  j["predictor"] = {{"ball_rmse_mm", R(r.predictor_mm.rmse)},
                    {"ball_p95_mm", R(r.predictor_mm.p95)},
                    {"ball_max_mm", R(r.predictor_mm.max)},
                    {"n", r.predictor_mm.n}};
  json goals = json::array();
  for (const auto& g : r.goals) {
    goals.push_back({{"time_s", R(g.time_s)},
                     {"team", TeamName(g.scorer)},
                     {"x", R(g.ball.x)},
                     {"y", R(g.ball.y)}});
  }
  j["goals"] = goals;
  j["final_hash"] = r.final_hash;
  if (timing) {
    j["wall_s"] = R(r.wall_s);
    j["realtime_factor"] = R(r.realtime_factor);
    j["vision_ms_mean"] = R(r.vision_ms_mean);
  }
  return j;
}

MatchResult ResultFromJson(const json& j) {
  try {
    MatchResult r;
    r.index = j.value("index", static_cast<std::int64_t>(-1));
    r.seed = j.at("seed").get<std::uint64_t>();
    r.duration_s = j.at("duration_s").get<double>();
    r.mode = ParseMode(j.at("mode").get<std::string>());
    r.swapped = j.at("swapped").get<bool>();
    r.home = TeamFrom(j.at("home"));
    r.away = TeamFrom(j.at("away"));
    r.frames = j.at("frames").get<int>();
    r.kickoffs = j.at("kickoffs").get<int>();
    r.free_balls = j.at("free_balls").get<int>();
    const json& v = j.at("vision");
    r.vision.ball_mm = {v.at("ball_n").get<int>(), v.at("ball_rmse_mm").get<double>(),
                        v.at("ball_p95_mm").get<double>(), v.at("ball_max_mm").get<double>()};
    r.vision.robot_mm = {v.at("robot_n").get<int>(), v.at("robot_rmse_mm").get<double>(),
                         v.at("robot_p95_mm").get<double>(), v.at("robot_max_mm").get<double>()};
    r.vision.heading_deg = {v.at("robot_n").get<int>(), v.at("heading_rmse_deg").get<double>(),
                            v.at("heading_p95_deg").get<double>(),
                            v.at("heading_max_deg").get<double>()};
    r.vision.ball_found_rate = v.at("ball_found_rate").get<double>();
    r.vision.window_hit_rate = v.at("window_hit_rate").get<double>();
    r.vision.frames_dropped = v.at("frames_dropped").get<int>();
    const json& p = j.at("predictor");
    r.predictor_mm = {p.at("n").get<int>(), p.at("ball_rmse_mm").get<double>(),
                      p.at("ball_p95_mm").get<double>(), p.at("ball_max_mm").get<double>()};
    for (const auto& g : j.at("goals")) {
      GoalEvent e;
      e.time_s = g.at("time_s").get<double>();
      e.scorer = g.at("team").get<std::string>() == "blue" ? TeamColor::kBlue : TeamColor::kYellow;
      e.ball = {g.at("x").get<double>(), g.at("y").get<double>()};
      r.goals.push_back(e);
    }
    r.final_hash = j.at("final_hash").get<std::uint64_t>();
    r.wall_s = j.value("wall_s", 0.0);
    r.realtime_factor = j.value("realtime_factor", 0.0);
    r.vision_ms_mean = j.value("vision_ms_mean", 0.0);
    return r;
  } catch (const json::exception& e) {
    throw std::invalid_argument(std::string("bad match record: ") + e.what());
  }
}

std::string HumanSummary(const MatchResult& r) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(1);
  o << "match seed " << r.seed << ", " << r.duration_s << " s, " << ModeName(r.mode) << " mode\n";
  auto team = [&](const char* label, const TeamResult& t) {
    o << "  " << label << " (" << TeamName(t.color) << ", " << t.controller << "): " << t.goals
      << " goals, " << t.shots << " shots (" << t.shots_on_target << " on target), possession "
      << 100.0 * t.possession << " %";
    if (t.time_to_first_shot_s) o << ", first shot at " << *t.time_to_first_shot_s << " s";
    o << "\n";
  };
  team("home", r.home);
  team("away", r.away);
  o.precision(2);
  o << "  frames " << r.frames << ", kickoffs " << r.kickoffs << ", free balls " << r.free_balls
    << ", wall " << r.wall_s << " s (" << r.realtime_factor << "x real time)\n";
  if (r.mode == Mode::kVision) {
    o << "  vision: ball rmse " << r.vision.ball_mm.rmse << " mm (p95 " << r.vision.ball_mm.p95
      << "), robots rmse " << r.vision.robot_mm.rmse << " mm, heading rmse "
      << r.vision.heading_deg.rmse << " deg, ball found " << 100.0 * r.vision.ball_found_rate
      << " %, window hits " << 100.0 * r.vision.window_hit_rate << " %\n";
  }
  o << "  predictor: ball rmse " << r.predictor_mm.rmse << " mm (p95 " << r.predictor_mm.p95
    << ")\n";
  return o.str();
}

}  // namespace sb::match
