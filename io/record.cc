#include "io/record.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "common/hash.h"
#include "io/build_info.h"
#include "io/files.h"
#include "io/pattern_io.h"
#include "io/scenario_io.h"

#ifndef SB_VERSION
#define SB_VERSION "unknown"
#endif

namespace sb::io {
namespace {

// An integer field: a JSON integer that fits T. nlohmann's get<T> converts a float
// (e.g. 3e19) to T without a check, which is undefined (found by fuzz_jsonl).
template <typename T>
T Integer(const json& v) {
  if (!v.is_number_integer()) throw std::invalid_argument("expected an integer, got " + v.dump());
  if (v.is_number_unsigned()) {
    const auto u = v.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(std::numeric_limits<T>::max())) {
      throw std::invalid_argument("integer " + v.dump() + " out of range");
    }
    return static_cast<T>(u);
  }
  const auto i = v.get<std::int64_t>();
  if (i < static_cast<std::int64_t>(std::numeric_limits<T>::min()) ||
      (i > 0 &&
       static_cast<std::uint64_t>(i) > static_cast<std::uint64_t>(std::numeric_limits<T>::max()))) {
    throw std::invalid_argument("integer " + v.dump() + " out of range");
  }
  return static_cast<T>(i);
}

using match::ControllerKind;
using match::MatchResult;
using match::TeamResult;

// Rounds to 1e-6 so the text is stable and short; the values themselves are deterministic.
double R(double v) { return std::isfinite(v) ? std::round(v * 1e6) / 1e6 : 0.0; }

template <typename T>
json OrNull(const std::optional<T>& v) {
  return v ? json(R(*v)) : json(nullptr);
}

json TeamJson(const TeamResult& t) {
  json j = {{"controller", t.external ? "external" : ChoiceName(t.controller)},
            {"color", TeamName(t.color)},
            {"attack_sign", t.attack_sign},
            {"goals", t.goals},
            {"shots", t.shots},
            {"shots_on_target", t.shots_on_target},
            {"possession", R(t.possession)}};
  j["time_to_first_shot_s"] = OrNull(t.time_to_first_shot_s);
  return j;
}

template <typename E>
E Choice(const json& j, const char* key) {
  return ParseChoice<E>(j.at(key).get<std::string>(), key);
}

TeamResult TeamFrom(const json& j) {
  TeamResult t;
  t.external = j.at("controller") == "external";
  if (!t.external) t.controller = Choice<ControllerKind>(j, "controller");
  t.color = Choice<TeamColor>(j, "color");
  t.attack_sign = Integer<int>(j.at("attack_sign"));
  t.goals = Integer<int>(j.at("goals"));
  t.shots = Integer<int>(j.at("shots"));
  t.shots_on_target = Integer<int>(j.at("shots_on_target"));
  t.possession = j.at("possession").get<double>();
  const json& f = j.at("time_to_first_shot_s");
  if (!f.is_null()) t.time_to_first_shot_s = f.get<double>();
  return t;
}

match::ErrorStats StatsFrom(const json& j, const std::string& n_key, const std::string& prefix,
                            const std::string& unit) {
  return {Integer<int>(j.at(n_key)), j.at(prefix + "_rmse_" + unit).get<double>(),
          j.at(prefix + "_p95_" + unit).get<double>(), j.at(prefix + "_max_" + unit).get<double>()};
}

// A team's gains (exact) and its rule base's FNV-1a hash (null: the shipped one).
json SettingsJson(const match::ControllerSettings& s) {
  const controller::MotionGains& g = s.gains;
  json rules = nullptr;
  if (s.rules) {
    Fnv1a h;
    h.Add(s.rules->text);
    rules = HashHex(h.value());
  }
  return {{"k_d", g.k_d},
          {"k_a", g.k_a},
          {"k_a_turn", g.k_a_turn},
          {"creep_speed_cmps", g.creep_speed_cmps},
          {"creep_gain_per_s", g.creep_gain_per_s},
          {"arrive_radius_cm", g.arrive_radius_cm},
          {"near_band_cm", g.near_band_cm},
          {"rules_hash", rules},
          {"arrival",
           {{"rule", ChoiceName(s.arrival.rule)},
            {"radius_cm", s.arrival.radius_cm},
            {"heading_tol_deg", s.arrival.heading_tol_deg}}}};
}

// A pattern by name and content: an edited file under the same name is another run.
json PatternJson(const RobotPattern& p) {
  Fnv1a h;
  h.Add(std::string_view(PatternToYaml(p)));
  return {{"name", p.name}, {"hash", HashHex(h.value())}};
}

// The kickoff placement of the defaults: no robot or ball placed, yellow kicks off.
bool IsPlainKickoff(const match::InitialState& s) {
  return s.kicking_team == TeamColor::kYellow && !s.explicit_robots && s.robots.empty() && !s.ball;
}

// The start placement, exact: a match placed otherwise or kicked off by the other team is
// another run.
json InitialJson(const match::InitialState& s) {
  const auto pose = [](const Pose2& p) { return json::array({p.x, p.y, p.theta}); };
  json robots = json::array();
  for (const match::RobotSetup& r : s.robots) {
    robots.push_back(
        {{"robot", RobotName(r.id)},
         {"active", r.active},
         {"pose", pose(r.pose)},
         {"twist", json::array({r.twist.vx, r.twist.vy, r.twist.omega})},
         {"goto", r.goto_target ? pose(*r.goto_target) : json(nullptr)},
         {"controller", r.controller ? json(ChoiceName(*r.controller)) : json(nullptr)}});
  }
  json ball = nullptr;
  if (s.ball) {
    ball = {{"pos", json::array({s.ball->pos.x, s.ball->pos.y})},
            {"vel", json::array({s.ball->vel.x, s.ball->vel.y})}};
  }
  return {{"kicking_team", TeamName(s.kicking_team)},
          {"explicit_robots", s.explicit_robots},
          {"robots", robots},
          {"ball", ball}};
}

}  // namespace

const char* ProgramVersion() { return SB_VERSION; }

json RunJson(const match::MatchOptions& o, std::uint64_t base_seed, std::int64_t matches,
             std::optional<std::uint64_t> config_hash) {
  auto keeper = [](const std::optional<ControllerKind>& k) {
    return k ? json(ChoiceName(*k)) : json(nullptr);
  };
  // Exact values (no rounding): two runs that differ by an ulp are different runs.
  const auto Exact = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
  const match::CameraOverrides& c = o.camera;
  json run = {
      {"version", ProgramVersion()},
      {"base_seed", base_seed},
      {"matches", matches},
      {"duration_s", o.duration_s},
      {"mode", ChoiceName(o.mode)},
      {"home", ChoiceName(o.yellow_controller)},
      {"away", ChoiceName(o.blue_controller)},
      {"keepers",
       {{"home", keeper(o.yellow_keeper_controller)}, {"away", keeper(o.blue_keeper_controller)}}},
      {"period_ms", o.period_ms},
      {"latency_ms", o.latency_ms},
      {"predictor", ChoiceName(o.predictor)},
      {"calibration", ChoiceName(o.calib_model)},
      {"forecast_steps", o.forecast_steps},
      {"referee",
       {{"enabled", o.referee},
        {"two_halves", o.two_halves},
        {"switch_sides_at_half", o.switch_sides_at_half},
        {"stuck_s", Exact(o.stuck_s)}}},
      {"camera",
       {{"noise_sigma", Exact(c.noise_sigma)},
        {"vignetting", Exact(c.vignetting)},
        {"flicker", Exact(c.flicker)},
        {"exposure_s", Exact(c.exposure_s)},
        {"drop_rate", Exact(c.drop_rate)},
        {"tilt_deg", Exact(c.tilt_deg)},
        {"k1", Exact(c.k1)}}},
      {"patterns", {{"home", PatternJson(o.patterns[0])}, {"away", PatternJson(o.patterns[1])}}},
      {"truth_noise",
       {{"pos_sigma_m", o.truth_noise.pos_sigma_m},
        {"heading_sigma_rad", o.truth_noise.heading_sigma_rad},
        {"drop_rate", o.truth_noise.drop_rate}}},
      {"controllers",
       {{"home", SettingsJson(o.settings[0])}, {"away", SettingsJson(o.settings[1])}}},
      {"config_hash", config_hash ? json(HashHex(*config_hash)) : json(nullptr)}};
  // The camera keys beyond the first seven only when set, so other runs' records are as before.
  json& cam = run["camera"];
  const auto more = [&](const char* key, const auto& v) {
    if (v) cam[key] = *v;
  };
  more("width_px", c.width_px);
  more("height_px", c.height_px);
  if (c.position) cam["position"] = json::array({c.position->x, c.position->y, c.position->z});
  more("roll_deg", c.roll_deg);
  more("yaw_deg", c.yaw_deg);
  more("fov_y_deg", c.fov_y_deg);
  more("k2", c.k2);
  more("lighting_gradient", c.lighting_gradient);
  more("light_gain", c.light_gain);
  more("max_blur_samples", c.max_blur_samples);
  if (!c.palette.empty()) {
    json list = json::array();  // in file order: a new class's place in the palette is part of it
    for (const camera::ClassColor& cc : c.palette) {
      list.push_back({{"name", cc.name}, {"rgb", {cc.bgr[2], cc.bgr[1], cc.bgr[0]}}});
    }
    cam["palette"] = list;
  }
  // Sides and start placement only when not the defaults, so other runs' records are as before.
  if (!o.yellow_defends_left) run["yellow_defends_left"] = false;
  if (!IsPlainKickoff(o.initial)) run["initial"] = InitialJson(o.initial);
  // Only when set, so the records of runs without faults are as before.
  if (o.faults.Any()) {
    json battery = json::object();
    for (int i = 0; i < kNumRobots; ++i) {
      if (o.faults.battery_out_s[i]) battery[RobotName(RobotAt(i))] = *o.faults.battery_out_s[i];
    }
    run["faults"] = {{"drop_burst_per_s", o.faults.drop_burst_per_s},
                     {"drop_burst_frames", o.faults.drop_burst_frames},
                     {"battery_out_s", battery}};
    // The later faults only when set, so records of the first two kinds stay as they were.
    const match::Faults& f = o.faults;
    json& jf = run["faults"];
    json removed = json::object();
    for (int i = 0; i < kNumRobots; ++i) {
      if (f.remove_s[i]) removed[RobotName(RobotAt(i))] = *f.remove_s[i];
    }
    if (!removed.empty()) jf["remove_s"] = removed;
    if (!f.occlusions.empty()) {
      json list = json::array();
      for (const match::Occlusion& oc : f.occlusions) {
        json e = {{"at_s", oc.at_s}, {"frames", oc.frames}};
        e["rect_m"] = oc.rect_m ? json(*oc.rect_m) : json(nullptr);
        list.push_back(e);
      }
      jf["occlusions"] = list;
    }
    if (f.slip_burst_per_s > 0.0) {
      jf["slip"] = {{"per_s", f.slip_burst_per_s},
                    {"frames", f.slip_burst_frames},
                    {"fraction", f.slip_fraction}};
    }
    if (f.latency_spike_per_s > 0.0) {
      jf["latency_spike"] = {{"per_s", f.latency_spike_per_s},
                             {"frames", f.latency_spike_frames},
                             {"ms", f.latency_spike_ms}};
    }
    if (f.light_step)
      jf["light_step"] = {{"at_s", f.light_step->at_s}, {"gain", f.light_step->gain}};
    if (f.camera_bump) {
      jf["camera_bump"] = {{"at_s", f.camera_bump->at_s},
                           {"du_px", f.camera_bump->du_px},
                           {"dv_px", f.camera_bump->dv_px},
                           {"rot_deg", f.camera_bump->rot_deg}};
    }
    if (f.color_drift) {
      jf["color_drift"] = {{"hue_deg_per_min", f.color_drift->hue_deg_per_min},
                           {"gain_per_min", f.color_drift->gain_per_min}};
    }
  }
  // Last, so the keys above keep their place in every record.
  run["build"] = BuildJson();
  run["cpu"] = CpuJson();
  return run;
}

json RunProper(const json& run) {
  json proper = run;
  if (proper.is_object()) {
    proper.erase("build");
    proper.erase("cpu");
  }
  return proper;
}

json ToJson(const Record& rec, bool timing) {
  const MatchResult& r = rec.result;
  json j;
  j["run"] = rec.run;
  if (r.index >= 0) j["index"] = r.index;
  j["seed"] = r.seed;
  j["swapped"] = r.swapped;
  json kick = json::array();
  for (TeamColor t : r.half_kickoffs) kick.push_back(TeamName(t));
  j["half_kickoffs"] = kick;
  j["home"] = TeamJson(r.home);
  j["away"] = TeamJson(r.away);
  j["frames"] = r.frames;
  j["kickoffs"] = r.kickoffs;
  j["free_balls"] = r.free_balls;
  j["vision"] = {{"ball_rmse_mm", R(r.vision.ball_mm.rmse)},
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
  j["predictor"] = {{"ball_rmse_mm", R(r.predictor_mm.rmse)},
                    {"ball_p95_mm", R(r.predictor_mm.p95)},
                    {"ball_max_mm", R(r.predictor_mm.max)},
                    {"n", r.predictor_mm.n}};
  // Only in runs with faults, so the records of runs without them stay byte for byte.
  if (rec.run.contains("faults")) j["predictor"]["coasting_frames"] = r.coasting_frames;
  json goals = json::array();
  for (const auto& g : r.goals) {
    goals.push_back({{"time_s", R(g.time_s)},
                     {"team", TeamName(g.scorer)},
                     {"x", R(g.ball.x)},
                     {"y", R(g.ball.y)}});
  }
  j["goals"] = goals;
  j["final_hash"] = r.final_hash;
  if (!r.rule_stats[0].empty() || !r.rule_stats[1].empty()) {
    json rs = json::object();
    for (int team = 0; team < 2; ++team) {
      if (r.rule_stats[team].empty()) continue;
      json list = json::array();
      for (const auto& s : r.rule_stats[team]) {
        list.push_back({{"rule", s.rule}, {"activation_share", R(s.activation_share)}});
      }
      rs[TeamName(static_cast<TeamColor>(team))] = list;
    }
    j["rule_stats"] = rs;
  }
  // Only when there is one, so the records of plausible runs stay byte for byte.
  if (!r.warnings.empty()) j["warnings"] = r.warnings;
  if (timing) {
    j["timing"] = {{"wall_s", R(r.timing.wall_s)},
                   {"realtime_factor", R(r.timing.realtime_factor)},
                   {"vision_ms_mean", R(r.timing.vision_ms_mean)},
                   {"windowed_rate", R(r.timing.windowed_rate)}};
  }
  return j;
}

Record RecordFromJson(const json& j) {
  try {
    // serve's record of an interrupted match: summing it would count a short match as one.
    if (j.contains("partial") && j.at("partial") == true) {
      throw std::invalid_argument("a partial record (serve interrupted at " +
                                  j.value("played_s", json(0.0)).dump() +
                                  " s), not a whole match: remove the line");
    }
    Record rec;
    rec.run = j.at("run");
    MatchResult& r = rec.result;
    r.index = j.contains("index") ? Integer<std::int64_t>(j.at("index")) : -1;
    // Sizes inside a file are checked before anything is sized by them (merge lists
    // the missing indices of the run).
    const std::int64_t matches = Integer<std::int64_t>(rec.run.at("matches"));
    if (matches < 1 || matches > kMaxMatches) {
      throw std::invalid_argument("run.matches " + std::to_string(matches) + " is not in 1.." +
                                  std::to_string(kMaxMatches));
    }
    if (j.contains("index") && (r.index < 0 || r.index >= matches)) {
      throw std::invalid_argument("index " + std::to_string(r.index) + " is not in 0.." +
                                  std::to_string(matches - 1) + " (run.matches)");
    }
    r.seed = Integer<std::uint64_t>(j.at("seed"));
    r.duration_s = rec.run.at("duration_s").get<double>();
    r.mode = Choice<match::Mode>(rec.run, "mode");
    r.swapped = j.at("swapped").get<bool>();
    for (const auto& k : j.at("half_kickoffs")) {
      r.half_kickoffs.push_back(ParseChoice<TeamColor>(k.get<std::string>(), "half_kickoffs"));
    }
    r.home = TeamFrom(j.at("home"));
    r.away = TeamFrom(j.at("away"));
    r.frames = Integer<int>(j.at("frames"));
    r.kickoffs = Integer<int>(j.at("kickoffs"));
    r.free_balls = Integer<int>(j.at("free_balls"));
    const json& v = j.at("vision");
    r.vision.ball_mm = StatsFrom(v, "ball_n", "ball", "mm");
    r.vision.robot_mm = StatsFrom(v, "robot_n", "robot", "mm");
    r.vision.heading_deg = StatsFrom(v, "robot_n", "heading", "deg");
    r.vision.ball_found_rate = v.at("ball_found_rate").get<double>();
    r.vision.window_hit_rate = v.at("window_hit_rate").get<double>();
    r.vision.frames_dropped = Integer<int>(v.at("frames_dropped"));
    r.predictor_mm = StatsFrom(j.at("predictor"), "n", "ball", "mm");
    if (j.at("predictor").contains("coasting_frames")) {
      r.coasting_frames = Integer<int>(j.at("predictor").at("coasting_frames"));
    }
    for (const auto& g : j.at("goals")) {
      match::GoalEvent e;
      e.time_s = g.at("time_s").get<double>();
      e.scorer = ParseChoice<TeamColor>(g.at("team").get<std::string>(), "goals.team");
      e.ball = {g.at("x").get<double>(), g.at("y").get<double>()};
      r.goals.push_back(e);
    }
    r.final_hash = Integer<std::uint64_t>(j.at("final_hash"));
    if (j.contains("warnings")) {
      for (const auto& w : j.at("warnings")) r.warnings.push_back(w.get<std::string>());
    }
    if (j.contains("timing")) {
      const json& t = j.at("timing");
      r.timing = {t.at("wall_s").get<double>(), t.at("realtime_factor").get<double>(),
                  t.at("vision_ms_mean").get<double>(), t.value("windowed_rate", 0.0)};
    }
    return rec;
  } catch (const json::exception& e) {
    throw std::invalid_argument(std::string("bad match record: ") + e.what());
  }
}

std::string JsonlLine(const Record& r) { return ToJson(r).dump() + "\n"; }

JsonlFile ReadJsonl(const std::string& path, bool allow_partial_tail) {
  return ParseJsonl(ReadInputFile(path, kMaxJsonlBytes), path, allow_partial_tail);
}

JsonlFile ParseJsonl(const std::string& text, const std::string& path, bool allow_partial_tail) {
  JsonlFile out;
  std::size_t pos = 0;
  int n = 0;
  while (pos < text.size()) {
    ++n;
    const std::size_t nl = text.find('\n', pos);
    const bool complete = nl != std::string::npos;
    const std::string line = text.substr(pos, complete ? nl - pos : std::string::npos);
    const std::size_t next = complete ? nl + 1 : text.size();
    if (line.find_first_not_of(" \t\r") == std::string::npos) {
      pos = next;
      if (complete) out.good_bytes = next;
      continue;
    }
    try {
      out.records.push_back(RecordFromJson(json::parse(line)));
      out.lines.push_back(n);
    } catch (const std::exception& e) {
      if (!complete && allow_partial_tail) {
        out.partial_tail = true;
        break;
      }
      throw ConfigError(path + ":" + std::to_string(n) + ": " + e.what());
    }
    out.good_bytes = next;
    pos = next;
  }
  return out;
}

std::optional<std::string> FirstDifference(const json& a, const json& b,
                                           const std::string& prefix) {
  if (a.is_object() && b.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it) {
      const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
      if (!b.contains(it.key())) return key + ": " + it.value().dump() + " vs (absent)";
      if (auto d = FirstDifference(it.value(), b.at(it.key()), key)) return d;
    }
    for (auto it = b.begin(); it != b.end(); ++it) {
      if (!a.contains(it.key())) {
        const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
        return key + ": (absent) vs " + it.value().dump();
      }
    }
    return std::nullopt;
  }
  if (a == b) return std::nullopt;
  return (prefix.empty() ? std::string("value") : prefix) + ": " + a.dump() + " vs " + b.dump();
}

std::string HumanSummary(const MatchResult& r) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(1);
  o << "match seed " << r.seed << ", " << r.duration_s << " s, " << ChoiceName(r.mode) << " mode\n";
  auto team = [&](const char* label, const TeamResult& t) {
    o << "  " << label << " (" << TeamName(t.color) << ", "
      << (t.external ? "external" : ChoiceName(t.controller)) << "): " << t.goals
      << (t.goals == 1 ? " goal, " : " goals, ") << t.shots
      << (t.shots == 1 ? " shot (" : " shots (") << t.shots_on_target << " on target), possession "
      << 100.0 * t.possession << " %";
    if (t.time_to_first_shot_s) o << ", first shot at " << *t.time_to_first_shot_s << " s";
    o << "\n";
  };
  team("home", r.home);
  team("away", r.away);
  o.precision(2);
  o << "  frames " << r.frames << ", kickoffs " << r.kickoffs << ", free balls " << r.free_balls
    << ", wall " << r.timing.wall_s << " s (" << r.timing.realtime_factor << "x real time)\n";
  if (r.mode == match::Mode::kVision) {
    o << "  vision: ball rmse " << r.vision.ball_mm.rmse << " mm (p95 " << r.vision.ball_mm.p95
      << "), robots rmse " << r.vision.robot_mm.rmse << " mm, heading rmse "
      << r.vision.heading_deg.rmse << " deg, ball found " << 100.0 * r.vision.ball_found_rate
      << " %, window hits " << 100.0 * r.vision.window_hit_rate << " %\n";
  }
  o << "  predictor: ball rmse " << r.predictor_mm.rmse << " mm (p95 " << r.predictor_mm.p95
    << ")\n";
  return o.str();
}

}  // namespace sb::io
