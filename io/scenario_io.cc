#include "io/scenario_io.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "common/angle.h"
#include "common/hash.h"
#include "common/locations.h"
#include "io/camera_io.h"
#include "io/controller_io.h"
#include "sim/sim.h"

namespace sb::io {
namespace {

using match::ControllerKind;
using match::Expectations;
using match::InitialState;
using match::Mode;
using match::PoseWithin;
using match::RobotSetup;
using match::TeamWithin;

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
    c.GetChoice("team", &t.team);
    c.Require("s", &t.s);
    c.Finish();
  }
  if (!(t.s > 0.0) || !std::isfinite(t.s)) m.Fail(v, key, "time must be > 0");
  return t;
}

// The required `robot: yellow1` key of a mapping.
RobotId ReadRobot(StrictMap& r) {
  std::string name;
  r.Require("robot", &name);
  try {
    return ParseRobotName(name);
  } catch (const std::invalid_argument& ex) {
    r.Fail(r.Raw("robot"), "robot", ex.what());
  }
}

// The fastest ball a scenario may start with: well above any kick the robots
// (1.2 m/s wheels) can give, far below what would tunnel the 1 ms physics step.
constexpr double kMaxBallStartSpeedMps = 10.0;

std::string Cm(double m) {
  std::ostringstream s;
  s << m * 100.0 << " cm";
  return s.str();
}

// Physically impossible start placements are refused here, with the file and
// line, rather than by the sim later without either.
void CheckPlacement(StrictMap& m, const match::InitialState& init, const YAML::Node& ball_node,
                    const std::vector<YAML::Node>& robot_nodes) {
  const sim::SimConfig sc;
  const double half = 0.5 * sc.robot.size_m, r_ball = sc.ball.radius_m;
  if (init.ball) {
    const BallState& b = *init.ball;
    if (!sim::InsidePitch(sc.field, b.pos, r_ball)) {
      m.Fail(ball_node, "ball.pos",
             "the ball (radius " + Cm(r_ball) + ") is outside the pitch or inside a wall");
    }
    if (std::hypot(b.vel.x, b.vel.y) > kMaxBallStartSpeedMps) {
      m.Fail(ball_node, "ball.vel",
             "faster than " + std::to_string(static_cast<int>(kMaxBallStartSpeedMps)) + " m/s");
    }
  }
  const double vmax = sc.robot.max_wheel_speed_mps;
  for (std::size_t i = 0; i < init.robots.size(); ++i) {
    const RobotSetup& r = init.robots[i];
    if (!r.active) continue;
    const std::string name = RobotName(r.id);
    const Vec2 p{r.pose.x, r.pose.y};
    if (!sim::InsidePitch(sc.field, p, half)) {
      m.Fail(robot_nodes[i], "robots",
             name + " is outside the pitch or inside a wall (its centre must be " + Cm(half) +
                 " from every wall)");
    }
    if (std::hypot(r.twist.vx, r.twist.vy) > vmax ||
        std::abs(r.twist.omega) > 2.0 * vmax / sc.robot.wheel_track_m) {
      m.Fail(robot_nodes[i], "robots", name + " moves faster than its wheels allow");
    }
    // Two cubes of side s overlap whenever their centres are closer than s.
    for (std::size_t j = 0; j < i; ++j) {
      const RobotSetup& q = init.robots[j];
      if (q.active && std::hypot(q.pose.x - p.x, q.pose.y - p.y) < sc.robot.size_m) {
        m.Fail(robot_nodes[i], "robots", name + " overlaps " + RobotName(q.id));
      }
    }
    if (init.ball && std::hypot(init.ball->pos.x - p.x, init.ball->pos.y - p.y) < half + r_ball) {
      m.Fail(robot_nodes[i], "robots", name + " overlaps the ball");
    }
    if (r.goto_target && !sim::InsidePitch(sc.field, {r.goto_target->x, r.goto_target->y}, half)) {
      m.Fail(robot_nodes[i], "robots", name + ": goto target is off the pitch");
    }
  }
}

// A burst fault: its rate needs a length.
void ReadBurst(StrictMap& f, const std::string& rate_key, double* rate,
               const std::string& frames_key, int* frames) {
  GetChecked(f, rate_key, rate, 0.0, 100.0);
  GetChecked(f, frames_key, frames, 0, 100000);
  if (*rate > 0.0 && *frames < 1)
    f.Fail(f.Raw(rate_key), rate_key, "needs " + frames_key + " >= 1");
}

// The faults beyond drop bursts and battery out (match/options.h, struct Faults).
void ReadMoreFaults(StrictMap& f, match::Faults* x) {
  {
    StrictMap r = f.Child("remove_s");  // {robot name: time}
    for (int i = 0; i < kNumRobots; ++i) {
      GetOptional(r, RobotName(RobotAt(i)), &x->remove_s[i], 0.0, 86400.0);
    }
    r.Finish();
  }
  if (f.Has("occlusions")) {
    const YAML::Node list = f.Raw("occlusions");
    if (!list.IsSequence() || list.size() > 1000) {
      f.Fail(list, "occlusions", "expected a list of at most 1000 {at_s, frames, rect_m}");
    }
    for (const auto& node : list) {
      StrictMap c(node, f.file(), "faults.occlusions");
      match::Occlusion oc;
      if (!c.Has("at_s")) c.Fail(node, "at_s", "is missing");
      GetChecked(c, "at_s", &oc.at_s, 0.0, 86400.0);
      GetChecked(c, "frames", &oc.frames, 1, 100000);
      if (c.Has("rect_m")) {
        const YAML::Node rn = c.Raw("rect_m");
        const auto v = ReadNumbers(c, "rect_m", 4, 4);
        if (!(v[2] > v[0] && v[3] > v[1]))
          c.Fail(rn, "rect_m", "needs [x0, y0, x1, y1] with x0 < x1, y0 < y1");
        oc.rect_m = std::array<double, 4>{v[0], v[1], v[2], v[3]};
      }
      c.Finish();
      x->occlusions.push_back(oc);
    }
  }
  ReadBurst(f, "slip_burst_per_s", &x->slip_burst_per_s, "slip_burst_frames",
            &x->slip_burst_frames);
  GetChecked(f, "slip_fraction", &x->slip_fraction, 0.0, 1.0);
  ReadBurst(f, "latency_spike_per_s", &x->latency_spike_per_s, "latency_spike_frames",
            &x->latency_spike_frames);
  GetChecked(f, "latency_spike_ms", &x->latency_spike_ms, 0, 2000);
  if (f.Has("light_step")) {
    StrictMap l = f.Child("light_step");
    match::LightStep ls;
    if (!l.Has("gain")) l.Fail(f.Raw("light_step"), "gain", "is missing");
    GetChecked(l, "at_s", &ls.at_s, 0.0, 86400.0);
    GetChecked(l, "gain", &ls.gain, 0.01, 4.0);
    l.Finish();
    x->light_step = ls;
  }
  if (f.Has("camera_bump")) {
    StrictMap b = f.Child("camera_bump");
    match::CameraBump cb;
    GetChecked(b, "at_s", &cb.at_s, 0.0, 86400.0);
    if (b.Has("shift_px")) {
      const YAML::Node sn = b.Raw("shift_px");
      const auto v = ReadNumbers(b, "shift_px", 2, 2);
      if (!(std::fabs(v[0]) <= 200.0 && std::fabs(v[1]) <= 200.0)) {
        b.Fail(sn, "shift_px", "must be within 200 px");
      }
      cb.du_px = v[0];
      cb.dv_px = v[1];
    }
    GetChecked(b, "rot_deg", &cb.rot_deg, -45.0, 45.0);
    b.Finish();
    x->camera_bump = cb;
  }
  if (f.Has("color_drift")) {
    StrictMap d = f.Child("color_drift");
    match::ColorDrift cd;
    GetChecked(d, "hue_deg_per_min", &cd.hue_deg_per_min, -360.0, 360.0);
    GetChecked(d, "gain_per_min", &cd.gain_per_min, -10.0, 10.0);
    d.Finish();
    x->color_drift = cd;
  }
}

Pose2 PoseFromDegrees(const std::vector<double>& v) {
  return {v[0], v[1], v.size() > 2 ? WrapAngle(DegToRad(v[2])) : 0.0};
}

// Expectation keys that could not fail, and where what they showed is tested now.
constexpr std::pair<const char*, const char*> kRetiredChecks[] = {
    {"slip_frames_above",
     "removed: it only showed that the slip injector ran (tests/match/faults_test.cc tests it)"},
    {"latency_spike_frames_above",
     "removed: it only showed that the spike injector ran (tests/match/faults_test.cc tests it)"},
    {"wheel_commands_within_limits",
     "removed: the controllers saturate by construction; `soccerbench scenario "
     "--check-invariants` checks every wheel command"},
};

void ReadExpectations(StrictMap& e, TeamColor test_team, Mode mode, Expectations* x) {
  for (const auto& [key, why] : kRetiredChecks) {
    if (e.Has(key)) e.Fail(e.Raw(key), key, why);
  }
  if (e.Has("goal_within_s")) x->goal_within = ReadTeamWithin(e, "goal_within_s", test_team);
  if (e.Has("shot_within_s")) x->shot_within = ReadTeamWithin(e, "shot_within_s", test_team);
  if (e.Has("touch_within_s")) x->touch_within = ReadTeamWithin(e, "touch_within_s", test_team);
  e.Get("no_goal", &x->no_goal);
  if (e.Has("no_goal_against")) {
    TeamColor t = TeamColor::kYellow;
    e.GetChoice("no_goal_against", &t);
    x->no_goal_against = t;
  }
  GetOptional(e, "ball_error_mm_p95_below", &x->ball_error_mm_p95_below, 0.0, 1e4);
  GetOptional(e, "predictor_error_mm_p95_below", &x->predictor_error_mm_p95_below, 0.0, 1e5);
  GetOptional(e, "ball_found_rate_above", &x->ball_found_rate_above, 0.0, 1.0);
  GetOptional(e, "free_ball_within_s", &x->free_ball_within_s, 0.0, 1e5);
  GetOptional(e, "robot_contact_within_s", &x->robot_contact_within_s, 1e-3, 1e5);
  GetOptional(e, "robot_overlap_mm_below", &x->robot_overlap_mm_below, 0.0, 100.0);
  // In truth mode a gap's end always brings the measurement back and an occluder always
  // withholds it: these two checks could not fail there.
  const bool truth = mode == Mode::kTruth;
  if (e.Has("reacquire_within_frames")) {
    if (truth) {
      e.Fail(e.Raw("reacquire_within_frames"), "reacquire_within_frames",
             "cannot fail in truth mode (the first frame after a gap measures the ball); use "
             "mode: vision, or coasting_error_mm_p95_below for the predictor");
    }
    int n = 0;
    GetChecked(e, "reacquire_within_frames", &n, 0, 100000);
    x->reacquire_within_frames = n;
  }
  if (e.Has("coasts_while_occluded") && truth) {
    e.Fail(e.Raw("coasts_while_occluded"), "coasts_while_occluded",
           "cannot fail in truth mode (the occluder withholds the measurement by construction: "
           "tests/match/faults_test.cc); use mode: vision, or coasting_error_mm_p95_below");
  }
  GetOptional(e, "battery_out_moves_below_m", &x->battery_out_moves_below_m, 0.0, 10.0);
  if (e.Has("coasting_frames_above")) {
    int n = 0;
    GetChecked(e, "coasting_frames_above", &n, 0, 100000000);
    x->coasting_frames_above = n;
  }
  GetOptional(e, "coasting_error_mm_p95_below", &x->coasting_error_mm_p95_below, 0.0, 1e5);
  e.Get("coasts_while_occluded", &x->coasts_while_occluded);
  e.Get("removed_robots_gone", &x->removed_robots_gone);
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
      p.robot = ReadRobot(r);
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

// The most seeds a scenario may run (a bound on its run time, not a statistical limit).
constexpr int kMaxSeeds = 10000;

// The Wilson 95 % lower bound of n passes in n seeds, n / (n + z^2): the most a min_rate
// can ask of `seeds: n` (equal to bench::Wilson(n, n).lo: tests/io/scenario_io_test.cc).
double AllPassLowerBound(int n) {
  constexpr double kZ = 1.959963984540054;  // the normal 97.5 % quantile
  return n / (n + kZ * kZ);
}

// "a, b, c": the checks of a scenario that min_rate and expect_fail_with may name.
std::string NameableChecks(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) {
    if (n == match::kInvariantCheck) continue;
    out += (out.empty() ? "" : ", ") + n;
  }
  return out.empty() ? "it has none" : "its checks: " + out;
}

// A check name in min_rate or expect_fail_with: one of the scenario's checks, not the
// invariant (it holds in every seed whatever the controller).
void CheckName(const StrictMap& m, const YAML::Node& at, const std::string& key,
               const std::string& name, const std::vector<std::string>& names) {
  if (name == match::kInvariantCheck) {
    m.Fail(at, key,
           std::string(match::kInvariantCheck) +
               " is an invariant: it must hold in every seed whatever the controller");
  }
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    m.Fail(at, key,
           "'" + name + "' is not a check of this scenario (" + NameableChecks(names) + ")");
  }
}

// min_rate: {check: least Wilson 95 % lower bound of passes / seeds}, each in (0, 1] and
// reachable with the scenario's seeds.
void ReadMinRate(StrictMap& m, Scenario* s) {
  StrictMap r = m.Child("min_rate");
  const std::vector<std::string> names = match::CheckNames(s->expect);
  const double most = AllPassLowerBound(s->seeds);
  for (const std::string& key : r.Keys()) {
    const YAML::Node v = r.Raw(key);
    CheckName(r, v, key, key, names);
    double min = 0.0;
    try {
      min = v.as<double>();
    } catch (const YAML::Exception&) {
      r.Fail(v, key, "expected a rate in (0, 1]");
    }
    if (!(min > 0.0 && min <= 1.0)) {
      r.Fail(v, key, "must be in (0, 1] (a min of 0 passes by construction)");
    }
    if (min > most) {
      std::ostringstream msg;
      msg.precision(3);
      msg << "cannot pass with seeds: " << s->seeds << " (" << s->seeds << " of " << s->seeds
          << " give a Wilson 95 % lower bound of " << most << "); ";
      if (min < 1.0) {
        constexpr double kZ2 = 1.959963984540054 * 1.959963984540054;
        msg << "needs seeds: " << static_cast<int>(std::ceil(min * kZ2 / (1.0 - min) - 1e-9))
            << " or more";
      } else {
        msg << "no number of seeds shows a rate of 1: leave the check out of min_rate to "
               "require every seed";
      }
      r.Fail(v, key, msg.str());
    }
    s->min_rate[key] = min;
  }
  r.Finish();
}

// expect_fail_with: {controller: [check, ...]}, the checks that must fail with it.
void ReadExpectFailWith(StrictMap& m, Scenario* s) {
  if (!m.Has("expect_fail_with")) return;
  const YAML::Node f = m.Raw("expect_fail_with");
  if (!f.IsMap()) {
    m.Fail(f, "expect_fail_with",
           "expected {controller: [check, ...]}: the checks that must fail with that "
           "controller, e.g. {proportional: [goal_within_s]}");
  }
  StrictMap c(f, m.file(), "expect_fail_with");
  const std::vector<std::string> names = match::CheckNames(s->expect);
  for (const std::string& key : c.Keys()) {
    const YAML::Node list = c.Raw(key);
    const auto kind = TryParseChoice<ControllerKind>(key);
    if (!kind) c.Fail(list, key, "'" + key + "' is not " + ChoiceList<ControllerKind>());
    if (!list.IsSequence() || list.size() == 0) {
      c.Fail(list, key, "expected a non-empty list of the checks that must fail");
    }
    std::vector<std::string>& out = s->expect_fail_with[*kind];
    for (const auto& item : list) {
      const std::string name = item.IsScalar() ? item.Scalar() : "";
      CheckName(c, item, key, name, names);
      if (std::find(out.begin(), out.end(), name) != out.end()) {
        c.Fail(item, key, "'" + name + "' is listed twice");
      }
      out.push_back(name);
    }
  }
  c.Finish();
}

Scenario ParseNode(const YAML::Node& root, const std::string& file, bool allow_expect,
                   const MatchOptions& base = MatchOptions{}) {
  StrictMap m(root, file);
  Scenario s;
  s.options = base;
  s.file = file;
  s.name = std::filesystem::path(file).stem().string();
  // Scenarios test behaviour: truth mode unless vision is the point. Match
  // configs start from the command's defaults.
  if (allow_expect) s.options.mode = Mode::kTruth;
  m.Get("name", &s.name);
  // The name becomes an output file name (scenario --plot DIR/<name>...): no path in it.
  if (m.Has("name") && (s.name.empty() || s.name.size() > 100 || s.name[0] == '.' ||
                        s.name.find_first_not_of(
                            "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_.-") !=
                            std::string::npos)) {
    m.Fail(m.Raw("name"), "name",
           "'" + s.name + "' is not a plain name (letters, digits, _ . -; at most 100)");
  }
  m.Get("description", &s.description);
  m.Get("seed", &s.seed);
  m.GetChoice("test_team", &s.test_team);
  ReadMatchOptions(m, &s.options);
  if (allow_expect) {
    GetChecked(m, "seeds", &s.seeds, 1, kMaxSeeds);
    StrictMap e = m.Child("expect");
    ReadExpectations(e, s.test_team, s.options.mode, &s.expect);
    ReadMinRate(m, &s);
    ReadExpectFailWith(m, &s);
  }
  m.Finish();
  try {
    match::Validate(s.options);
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
  m.GetChoice("mode", &o->mode);
  GetChecked(m, "duration_s", &o->duration_s, 1e-3, 86400.0);
  GetChecked(m, "period_ms", &o->period_ms, 1, 1000);
  GetChecked(m, "latency_ms", &o->latency_ms, 0, 2000);
  GetChecked(m, "forecast_steps", &o->forecast_steps, 0, 1000);
  m.Get("yellow_defends_left", &o->yellow_defends_left);
  m.GetChoice("predictor", &o->predictor);
  m.GetChoice("calibration", &o->calib_model);
  {
    StrictMap c = m.Child("controllers");
    c.GetChoice("yellow", &o->yellow_controller);
    c.GetChoice("blue", &o->blue_controller);
    c.Finish();
  }
  // Gains and the task's arrival for both teams (a controller file replaces a team's).
  if (m.Has("gains")) {
    controller::MotionGains g;
    ReadGains(m, "gains", &g);
    for (auto& s : o->settings) s.gains = g;
  }
  if (m.Has("arrival")) {
    controller::Arrival a;
    ReadArrival(m, "arrival", &a);
    for (auto& s : o->settings) s.arrival = a;
  }
  {
    StrictMap k = m.Child("keeper_controllers");
    for (const char* team : {"yellow", "blue"}) {
      if (!k.Has(team)) continue;
      ControllerKind kind = ControllerKind::kFuzzy;
      k.GetChoice(team, &kind);
      (team[0] == 'y' ? o->yellow_keeper_controller : o->blue_keeper_controller) = kind;
    }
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
    ReadCameraOverrides(c, &o->camera);
  }
  {
    StrictMap n = m.Child("truth_noise");
    // Converted only when given: a round trip through mm and degrees would move the
    // defaults by an ulp and change every noisy match.
    double mm = 0.0, deg = 0.0;
    if (n.Has("pos_sigma_mm")) {
      GetChecked(n, "pos_sigma_mm", &mm, 0.0, 1000.0);
      o->truth_noise.pos_sigma_m = mm * 1e-3;
    }
    if (n.Has("heading_sigma_deg")) {
      GetChecked(n, "heading_sigma_deg", &deg, 0.0, 180.0);
      o->truth_noise.heading_sigma_rad = DegToRad(deg);
    }
    GetChecked(n, "drop_rate", &o->truth_noise.drop_rate, 0.0, 0.95);
    n.Finish();
  }
  {
    StrictMap f = m.Child("faults");
    GetChecked(f, "drop_burst_per_s", &o->faults.drop_burst_per_s, 0.0, 100.0);
    GetChecked(f, "drop_burst_frames", &o->faults.drop_burst_frames, 0, 100000);
    if (o->faults.drop_burst_per_s > 0.0 && o->faults.drop_burst_frames < 1) {
      f.Fail(f.Raw("drop_burst_per_s"), "drop_burst_per_s", "needs drop_burst_frames >= 1");
    }
    StrictMap b = f.Child("battery_out_s");  // {robot name: time}
    for (int i = 0; i < kNumRobots; ++i) {
      GetOptional(b, RobotName(RobotAt(i)), &o->faults.battery_out_s[i], 0.0, 86400.0);
    }
    b.Finish();
    ReadMoreFaults(f, &o->faults);
    f.Finish();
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
  init.explicit_robots = start == "placed";
  m.GetChoice("kicking_team", &init.kicking_team);
  YAML::Node ball_node;
  std::vector<YAML::Node> robot_nodes;
  if (m.Has("ball")) {
    ball_node = m.Raw("ball");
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
      rs.id = ReadRobot(r);
      const std::string name = RobotName(rs.id);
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
      if (r.Has("controller")) {
        ControllerKind kind = ControllerKind::kFuzzy;
        r.GetChoice("controller", &kind);
        rs.controller = kind;
      }
      r.Finish();
      init.robots.push_back(rs);
      robot_nodes.push_back(node);
    }
  }
  CheckPlacement(m, init, ball_node, robot_nodes);
}

Scenario LoadScenario(const std::string& given) {
  const std::string path = ScenarioPath(given);
  if (path.empty()) {
    // Neither a file nor a shipped scenario: say where both were looked for.
    std::string where;
    if (given.find('/') == std::string::npos) {
      for (const std::string& d : DataDirs()) where += (where.empty() ? " in " : " or ") + d;
      const bool ext = std::filesystem::path(given).extension() == ".yaml";
      where = ", nor scenarios/" + given + (ext ? "" : ".yaml") + where;
    }
    throw ConfigError(given + ": no such file" + where);
  }
  return ParseNode(LoadYamlFile(path), path, /*allow_expect=*/true);
}

Scenario ParseScenario(const std::string& text, const std::string& name) {
  return ParseNode(LoadYamlString(text, name), name, /*allow_expect=*/true);
}

MatchOptions ParseMatchConfigNode(const YAML::Node& root, const std::string& name,
                                  const MatchOptions& base) {
  return ParseNode(root, name, /*allow_expect=*/false, base).options;
}

MatchConfigFile LoadMatchConfigFile(const std::string& given, const MatchOptions& base) {
  const std::string path = InputPath(given);
  // Read once: the same bytes are parsed and hashed.
  const std::string bytes = ReadInputFile(path, kMaxYamlBytes);
  const YAML::Node root = LoadYamlString(bytes, path);
  const Scenario s = ParseNode(root, path, /*allow_expect=*/false, base);
  MatchConfigFile out;
  out.options = s.options;
  if (root.IsMap() && root["seed"]) out.seed = s.seed;
  Fnv1a h;
  h.Add(bytes);
  out.content_hash = h.value();
  return out;
}

}  // namespace sb::io
