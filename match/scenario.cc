#include "match/scenario.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "common/angle.h"

namespace sb::match {
namespace {

std::vector<double> ReadNumbers(StrictMap& m, const std::string& key, std::size_t min_n,
                                std::size_t max_n) {
  const YAML::Node v = m.Raw(key);
  if (!v.IsSequence() || v.size() < min_n || v.size() > max_n) {
    m.Fail(v, key,
           "expected a list of " + std::to_string(min_n) +
               (min_n == max_n ? "" : ".." + std::to_string(max_n)) + " numbers");
  }
  std::vector<double> out;
  for (const auto& e : v) {
    double d = 0.0;
    try {
      d = e.as<double>();
    } catch (const YAML::Exception&) {
      m.Fail(e, key, "expected a number");
    }
    if (!std::isfinite(d)) m.Fail(e, key, "must be finite");
    out.push_back(d);
  }
  return out;
}

TeamColor ParseTeam(StrictMap& m, const std::string& key, const std::string& s,
                    const YAML::Node& at) {
  if (s == "yellow") return TeamColor::kYellow;
  if (s == "blue") return TeamColor::kBlue;
  m.Fail(at, key, "'" + s + "' is not yellow | blue");
}

std::string ReadController(StrictMap& m, const std::string& key, const std::string& dflt) {
  std::string s = dflt;
  m.Get(key, &s);
  if (s != "fuzzy" && s != "proportional") {
    m.Fail(m.Raw(key), key, "'" + s + "' is not fuzzy | proportional");
  }
  return s;
}

template <typename T>
void GetChecked(StrictMap& m, const std::string& key, T* out, T lo, T hi) {
  if (!m.Has(key)) return;
  T v = *out;
  m.Get(key, &v);
  if (!(v >= lo && v <= hi)) {
    std::ostringstream s;
    s << "must be in [" << lo << ", " << hi << "]";
    m.Fail(m.Raw(key), key, s.str());
  }
  *out = v;
}

void GetOptional(StrictMap& m, const std::string& key, std::optional<double>* out, double lo,
                 double hi) {
  if (!m.Has(key)) return;
  double v = 0.0;
  GetChecked(m, key, &v, lo, hi);
  *out = v;
}

// {team: yellow, s: 5} or a plain number (the test team).
TeamWithin ReadTeamWithin(StrictMap& m, const std::string& key, TeamColor dflt) {
  const YAML::Node v = m.Raw(key);
  TeamWithin t{dflt, 0.0};
  if (v.IsScalar()) {
    try {
      t.s = v.as<double>();
    } catch (const YAML::Exception&) {
      m.Fail(v, key, "expected seconds or {team, s}");
    }
  } else {
    StrictMap c = m.Child(key);
    std::string team = TeamName(dflt);
    c.Get("team", &team);
    t.team = ParseTeam(c, "team", team, c.Raw("team"));
    c.Require("s", &t.s);
    c.Finish();
  }
  if (!(t.s > 0.0) || !std::isfinite(t.s)) m.Fail(v, key, "time must be > 0");
  return t;
}

Pose2 PoseFromDegrees(const std::vector<double>& v) {
  return {v[0], v[1], v.size() > 2 ? WrapAngle(DegToRad(v[2])) : 0.0};
}

void ReadExpectations(StrictMap& e, TeamColor test_team, Expectations* x) {
  if (e.Has("goal_within_s")) x->goal_within = ReadTeamWithin(e, "goal_within_s", test_team);
  if (e.Has("shot_within_s")) x->shot_within = ReadTeamWithin(e, "shot_within_s", test_team);
  if (e.Has("touch_within_s")) x->touch_within = ReadTeamWithin(e, "touch_within_s", test_team);
  e.Get("no_goal", &x->no_goal);
  if (e.Has("no_goal_against")) {
    std::string t;
    e.Get("no_goal_against", &t);
    x->no_goal_against = ParseTeam(e, "no_goal_against", t, e.Raw("no_goal_against"));
  }
  GetOptional(e, "ball_error_mm_p95_below", &x->ball_error_mm_p95_below, 0.0, 1e4);
  GetOptional(e, "predictor_error_mm_p95_below", &x->predictor_error_mm_p95_below, 0.0, 1e5);
  GetOptional(e, "ball_found_rate_above", &x->ball_found_rate_above, 0.0, 1.0);
  GetOptional(e, "free_ball_within_s", &x->free_ball_within_s, 0.0, 1e5);
  e.Get("robots_stay_inside", &x->robots_stay_inside);
  const bool has_reach = e.Has("robot_reaches_pose_within_s");
  const YAML::Node reach = e.Raw("robot_reaches_pose_within_s");
  if (has_reach) {
    if (!reach.IsSequence() && !reach.IsMap()) {
      e.Fail(reach, "robot_reaches_pose_within_s", "expected a mapping or a list");
    }
    std::vector<YAML::Node> items;
    if (reach.IsSequence()) {
      for (const auto& it : reach) items.push_back(it);
    } else {
      items.push_back(reach);
    }
    for (const YAML::Node& item : items) {
      StrictMap r(item, e.file(), "expect.robot_reaches_pose_within_s");
      PoseWithin p;
      std::string name;
      r.Require("robot", &name);
      try {
        p.robot = ParseRobotName(name);
      } catch (const std::invalid_argument& ex) {
        r.Fail(r.Raw("robot"), "robot", ex.what());
      }
      if (!r.Has("pose")) r.Fail(item, "pose", "is missing");
      const auto v = ReadNumbers(r, "pose", 2, 3);
      p.pose = PoseFromDegrees(v);
      p.check_heading = v.size() == 3;
      GetChecked(r, "tol_m", &p.tol_m, 1e-4, 1.0);
      double tol_deg = RadToDeg(p.tol_rad);
      GetChecked(r, "tol_deg", &tol_deg, 0.01, 180.0);
      p.tol_rad = DegToRad(tol_deg);
      r.Require("s", &p.s);
      if (!(p.s > 0.0)) r.Fail(r.Raw("s"), "s", "must be > 0");
      r.Finish();
      x->reach.push_back(p);
    }
  }
  e.Finish();
}

Scenario ParseNode(const YAML::Node& root, const std::string& file, bool allow_expect) {
  StrictMap m(root, file);
  Scenario s;
  s.file = file;
  s.name = std::filesystem::path(file).stem().string();
  s.options.mode = Mode::kTruth;  // scenarios test behaviour; vision only where it is the point
  m.Get("name", &s.name);
  m.Get("description", &s.description);
  m.Get("seed", &s.seed);
  std::string team = "yellow";
  m.Get("test_team", &team);
  s.test_team = ParseTeam(m, "test_team", team, m.Raw("test_team"));
  ReadMatchOptions(m, &s.options);
  if (allow_expect) {
    StrictMap e = m.Child("expect");
    ReadExpectations(e, s.test_team, &s.expect);
    const bool has_fail = m.Has("expect_fail_with");
    const YAML::Node f = m.Raw("expect_fail_with");
    if (has_fail) {
      if (!f.IsSequence()) m.Fail(f, "expect_fail_with", "expected a list of controllers");
      for (const auto& c : f) {
        const std::string n = c.as<std::string>();
        if (n != "fuzzy" && n != "proportional") {
          m.Fail(c, "expect_fail_with", "'" + n + "' is not fuzzy | proportional");
        }
        s.expect_fail_with.push_back(n);
      }
    }
  }
  m.Finish();
  try {
    Validate(s.options);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(file + ": " + e.what());
  }
  return s;
}

}  // namespace

RobotId ParseRobotName(const std::string& s) {
  for (int team = 0; team < 2; ++team) {
    const std::string prefix = team == 0 ? "yellow" : "blue";
    if (s.size() == prefix.size() + 1 && s.compare(0, prefix.size(), prefix) == 0) {
      const int id = s.back() - '0';
      if (id >= 0 && id < kRobotsPerTeam) return {static_cast<TeamColor>(team), id};
    }
  }
  throw std::invalid_argument("'" + s + "' is not a robot name (yellow0..yellow2, blue0..blue2)");
}

std::string RobotName(RobotId r) { return std::string(TeamName(r.team)) + std::to_string(r.id); }

void ReadMatchOptions(StrictMap& m, MatchOptions* o) {
  if (m.Has("mode")) {
    std::string mode;
    m.Get("mode", &mode);
    try {
      o->mode = ParseMode(mode);
    } catch (const std::invalid_argument&) {
      m.Fail(m.Raw("mode"), "mode", "'" + mode + "' is not vision | truth");
    }
  }
  GetChecked(m, "duration_s", &o->duration_s, 1e-3, 86400.0);
  GetChecked(m, "period_ms", &o->period_ms, 1, 1000);
  GetChecked(m, "latency_ms", &o->latency_ms, 0, 2000);
  GetChecked(m, "forecast_steps", &o->forecast_steps, 0, 1000);
  m.Get("yellow_defends_left", &o->yellow_defends_left);
  if (m.Has("predictor")) {
    m.Get("predictor", &o->predictor);
    if (o->predictor != "kalman" && o->predictor != "gh") {
      m.Fail(m.Raw("predictor"), "predictor", "'" + o->predictor + "' is not kalman | gh");
    }
  }
  if (m.Has("calibration")) {
    m.Get("calibration", &o->calib_model);
    if (o->calib_model != "bilinear" && o->calib_model != "homography" &&
        o->calib_model != "camera") {
      m.Fail(m.Raw("calibration"), "calibration",
             "'" + o->calib_model + "' is not bilinear | homography | camera");
    }
  }
  {
    StrictMap c = m.Child("controllers");
    o->yellow_controller = ReadController(c, "yellow", o->yellow_controller);
    o->blue_controller = ReadController(c, "blue", o->blue_controller);
    c.Finish();
  }
  {
    StrictMap k = m.Child("keeper_controllers");
    if (k.Has("yellow")) o->yellow_keeper_controller = ReadController(k, "yellow", "fuzzy");
    if (k.Has("blue")) o->blue_keeper_controller = ReadController(k, "blue", "fuzzy");
    k.Finish();
  }
  {
    StrictMap r = m.Child("referee");
    r.Get("enabled", &o->referee);
    r.Get("two_halves", &o->two_halves);
    r.Get("switch_sides_at_half", &o->switch_sides_at_half);
    GetOptional(r, "stuck_s", &o->stuck_s, 0.05, 1e4);
    r.Finish();
  }
  {
    StrictMap c = m.Child("camera");
    GetOptional(c, "noise_sigma", &o->camera.noise_sigma, 0.0, 255.0);
    GetOptional(c, "vignetting", &o->camera.vignetting, 0.0, 1.0);
    GetOptional(c, "flicker", &o->camera.flicker, 0.0, 1.0);
    GetOptional(c, "exposure_s", &o->camera.exposure_s, 0.0, 0.035);
    GetOptional(c, "drop_rate", &o->camera.drop_rate, 0.0, 0.95);
    GetOptional(c, "tilt_deg", &o->camera.tilt_deg, -45.0, 45.0);
    GetOptional(c, "k1", &o->camera.k1, -1.0, 1.0);
    c.Finish();
  }
  {
    StrictMap n = m.Child("truth_noise");
    double mm = o->truth_noise.pos_sigma_m * 1e3, deg = RadToDeg(o->truth_noise.heading_sigma_rad);
    GetChecked(n, "pos_sigma_mm", &mm, 0.0, 1000.0);
    GetChecked(n, "heading_sigma_deg", &deg, 0.0, 180.0);
    GetChecked(n, "drop_rate", &o->truth_noise.drop_rate, 0.0, 0.95);
    o->truth_noise.pos_sigma_m = mm * 1e-3;
    o->truth_noise.heading_sigma_rad = DegToRad(deg);
    n.Finish();
  }
  // Start placement: kickoff by default; listing robots or a ball places them
  // exactly and leaves the unlisted robots off the pitch (unless start: kickoff).
  InitialState& init = o->initial;
  const bool placed = m.Has("robots") || m.Has("ball");
  std::string start = placed ? "placed" : "kickoff";
  m.Get("start", &start);
  if (start != "kickoff" && start != "placed") {
    m.Fail(m.Raw("start"), "start", "'" + start + "' is not kickoff | placed");
  }
  init.kickoff = start == "kickoff";
  init.explicit_robots = start == "placed";
  {
    std::string kt = TeamName(init.kicking_team);
    m.Get("kicking_team", &kt);
    init.kicking_team = ParseTeam(m, "kicking_team", kt, m.Raw("kicking_team"));
  }
  if (m.Has("ball")) {
    StrictMap b = m.Child("ball");
    BallState ball;
    if (!b.Has("pos")) b.Fail(m.Raw("ball"), "pos", "is missing");
    const auto p = ReadNumbers(b, "pos", 2, 2);
    ball.pos = {p[0], p[1]};
    if (b.Has("vel")) {
      const auto v = ReadNumbers(b, "vel", 2, 2);
      ball.vel = {v[0], v[1]};
    }
    b.Finish();
    init.ball = ball;
  }
  const bool has_robots = m.Has("robots");
  const YAML::Node robots = m.Raw("robots");
  if (has_robots) {
    if (!robots.IsSequence()) m.Fail(robots, "robots", "expected a list of robots");
    for (const auto& node : robots) {
      StrictMap r(node, m.file(), "robots");
      RobotSetup rs;
      std::string name;
      r.Require("robot", &name);
      try {
        rs.id = ParseRobotName(name);
      } catch (const std::invalid_argument& ex) {
        r.Fail(r.Raw("robot"), "robot", ex.what());
      }
      for (const auto& prev : init.robots) {
        if (prev.id == rs.id) r.Fail(r.Raw("robot"), "robot", name + " is listed twice");
      }
      r.Get("active", &rs.active);
      if (!r.Has("pose")) r.Fail(node, "pose", "is missing");
      rs.pose = PoseFromDegrees(ReadNumbers(r, "pose", 3, 3));
      if (r.Has("vel")) {
        const auto v = ReadNumbers(r, "vel", 2, 3);
        rs.twist = {v[0], v[1], v.size() > 2 ? DegToRad(v[2]) : 0.0};
      }
      if (r.Has("goto")) rs.goto_target = PoseFromDegrees(ReadNumbers(r, "goto", 3, 3));
      if (r.Has("controller")) rs.controller = ReadController(r, "controller", "fuzzy");
      r.Finish();
      init.robots.push_back(rs);
    }
  }
}

Scenario LoadScenario(const std::string& path) {
  return ParseNode(LoadYamlFile(path), path, /*allow_expect=*/true);
}

Scenario ParseScenario(const std::string& text, const std::string& name) {
  return ParseNode(LoadYamlString(text, name), name, /*allow_expect=*/true);
}

MatchOptions LoadMatchOptionsFile(const std::string& path, std::uint64_t* seed) {
  Scenario s = ParseNode(LoadYamlFile(path), path, /*allow_expect=*/false);
  if (seed && LoadYamlFile(path)["seed"]) *seed = s.seed;
  return s.options;
}

void SetTestController(Scenario* s, const std::string& controller) {
  if (controller != "fuzzy" && controller != "proportional") {
    throw std::invalid_argument("--controller: '" + controller + "' is not fuzzy | proportional");
  }
  (s->test_team == TeamColor::kYellow ? s->options.yellow_controller : s->options.blue_controller) =
      controller;
  for (auto& r : s->options.initial.robots) {
    if (r.id.team == s->test_team && r.controller) r.controller = controller;
  }
}

ScenarioProbe::ScenarioProbe(const Expectations& e, double half_length_m, double half_width_m,
                             double goal_depth_m)
    : e_(e),
      half_length_(half_length_m),
      half_width_(half_width_m),
      goal_depth_(goal_depth_m),
      reach_times_(e.reach.size()) {}

void ScenarioProbe::OnFrame(const FrameInfo& info) {
  const WorldState& w = *info.truth;
  for (std::size_t i = 0; i < e_.reach.size(); ++i) {
    if (reach_times_[i]) continue;
    const PoseWithin& p = e_.reach[i];
    const Pose2& q = w.robot(p.robot).pose;
    const bool pos_ok = std::hypot(q.x - p.pose.x, q.y - p.pose.y) <= p.tol_m;
    const bool head_ok =
        !p.check_heading || std::fabs(WrapAngle(q.theta - p.pose.theta)) <= p.tol_rad;
    if (pos_ok && head_ok && info.time_s <= p.s + 1e-9) reach_times_[i] = info.time_s;
  }
  for (int i = 0; i < kNumRobots; ++i) {
    const RobotState& r = w.robots[i];
    if (!r.active || !inside_) continue;
    const double x = std::fabs(r.pose.x), y = std::fabs(r.pose.y);
    if (!std::isfinite(x) || !std::isfinite(y) || y > half_width_ + 1e-3 ||
        x > half_length_ + goal_depth_ + 1e-3) {
      inside_ = false;
      std::ostringstream s;
      s << RobotName(RobotAt(i)) << " at (" << r.pose.x << ", " << r.pose.y
        << ") t=" << info.time_s;
      outside_detail_ = s.str();
    }
  }
  // A touch: the ball's velocity changes by more than rolling friction explains
  // while a robot of the team is within reach.
  if (last_ball_) {
    const Vec2 dv = w.ball.vel - last_ball_->vel;
    if (Norm(dv) > 0.15) {
      double best = 1e9;
      int who = -1;
      for (int i = 0; i < kNumRobots; ++i) {
        if (!w.robots[i].active) continue;
        const double d = Norm(Vec2{w.robots[i].pose.x, w.robots[i].pose.y} - w.ball.pos);
        if (d < best) best = d, who = i;
      }
      if (who >= 0 && best < 0.09) {
        auto& t = touch_s_[static_cast<int>(RobotAt(who).team)];
        if (!t) t = info.time_s;
      }
    }
  }
  last_ball_ = w.ball;
}

void ScenarioProbe::OnRestart(double time_s, bool kickoff) {
  if (!kickoff && !free_ball_s_) free_ball_s_ = time_s;
  last_ball_.reset();
}

ScenarioOutcome Evaluate(const Scenario& s, const MatchResult& r, const ScenarioProbe& probe) {
  ScenarioOutcome out;
  out.name = s.name;
  out.controller =
      s.test_team == TeamColor::kYellow ? s.options.yellow_controller : s.options.blue_controller;
  const Expectations& e = s.expect;
  auto fmt = [](double v) {
    std::ostringstream o;
    o.setf(std::ios::fixed);
    o.precision(3);
    o << v;
    return o.str();
  };
  auto first_goal = [&](TeamColor t) -> std::optional<double> {
    for (const auto& g : r.goals) {
      if (g.scorer == t) return g.time_s;
    }
    return std::nullopt;
  };
  auto team_result = [&](TeamColor t) -> const TeamResult& {
    return r.home.color == t ? r.home : r.away;
  };
  if (e.goal_within) {
    const auto g = first_goal(e.goal_within->team);
    out.checks.push_back({"goal_within_s", g && *g <= e.goal_within->s,
                          std::string(TeamName(e.goal_within->team)) + " first goal " +
                              (g ? "at " + fmt(*g) + " s" : "never") + " (limit " +
                              fmt(e.goal_within->s) + " s)"});
  }
  if (e.shot_within) {
    const auto& t = team_result(e.shot_within->team);
    const bool ok = t.time_to_first_shot_s && *t.time_to_first_shot_s <= e.shot_within->s;
    out.checks.push_back(
        {"shot_within_s", ok,
         std::string(TeamName(e.shot_within->team)) + " first shot " +
             (t.time_to_first_shot_s ? "at " + fmt(*t.time_to_first_shot_s) + " s" : "never") +
             " (limit " + fmt(e.shot_within->s) + " s)"});
  }
  if (e.touch_within) {
    const auto& t = probe.first_touch_s()[static_cast<int>(e.touch_within->team)];
    out.checks.push_back({"touch_within_s", t && *t <= e.touch_within->s,
                          std::string(TeamName(e.touch_within->team)) + " first touch " +
                              (t ? "at " + fmt(*t) + " s" : "never") + " (limit " +
                              fmt(e.touch_within->s) + " s)"});
  }
  if (e.no_goal) {
    out.checks.push_back({"no_goal", r.goals.empty(),
                          std::to_string(r.goals.size()) + " goals" +
                              (r.goals.empty() ? ""
                                               : " (first at " + fmt(r.goals[0].time_s) + " s by " +
                                                     TeamName(r.goals[0].scorer) + ")")});
  }
  if (e.no_goal_against) {
    const auto g = first_goal(Opponent(*e.no_goal_against));
    out.checks.push_back({"no_goal_against", !g,
                          std::string(TeamName(*e.no_goal_against)) + " conceded " +
                              (g ? "at " + fmt(*g) + " s" : "nothing")});
  }
  if (e.ball_error_mm_p95_below) {
    const bool ok = r.vision.ball_mm.n > 0 && r.vision.ball_mm.p95 < *e.ball_error_mm_p95_below;
    out.checks.push_back({"ball_error_mm_p95_below", ok,
                          "p95 " + fmt(r.vision.ball_mm.p95) + " mm over " +
                              std::to_string(r.vision.ball_mm.n) + " frames (limit " +
                              fmt(*e.ball_error_mm_p95_below) + ")"});
  }
  if (e.predictor_error_mm_p95_below) {
    const bool ok = r.predictor_mm.n > 0 && r.predictor_mm.p95 < *e.predictor_error_mm_p95_below;
    out.checks.push_back({"predictor_error_mm_p95_below", ok,
                          "p95 " + fmt(r.predictor_mm.p95) + " mm (limit " +
                              fmt(*e.predictor_error_mm_p95_below) + ")"});
  }
  if (e.ball_found_rate_above) {
    out.checks.push_back({"ball_found_rate_above",
                          r.vision.ball_found_rate > *e.ball_found_rate_above,
                          "found in " + fmt(100.0 * r.vision.ball_found_rate) + " % of frames"});
  }
  if (e.free_ball_within_s) {
    const auto f = probe.first_free_ball_s();
    out.checks.push_back(
        {"free_ball_within_s", f && *f <= *e.free_ball_within_s,
         "first free ball " + (f ? "at " + fmt(*f) + " s" : std::string("never"))});
  }
  for (std::size_t i = 0; i < e.reach.size(); ++i) {
    const auto& t = probe.reach_times()[i];
    out.checks.push_back(
        {"robot_reaches_pose_within_s", t.has_value(),
         RobotName(e.reach[i].robot) + " reached the pose " +
             (t ? "at " + fmt(*t) + " s" : "not within " + fmt(e.reach[i].s) + " s")});
  }
  if (e.robots_stay_inside) {
    out.checks.push_back({"robots_stay_inside", probe.robots_inside(),
                          probe.robots_inside() ? "all inside" : probe.outside_detail()});
  }
  // The containment invariant must hold whatever the controller; only the
  // behavioural checks are inverted for an expected failure.
  out.expectations_met = true;
  bool invariants = true;
  for (const auto& c : out.checks) {
    if (c.name == "robots_stay_inside") {
      invariants = invariants && c.passed;
    } else {
      out.expectations_met = out.expectations_met && c.passed;
    }
  }
  for (const auto& c : s.expect_fail_with) {
    if (c == out.controller) out.expected_failure = true;
  }
  out.passed = invariants && (out.expected_failure ? !out.expectations_met : out.expectations_met);
  return out;
}

}  // namespace sb::match
