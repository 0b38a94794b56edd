// Injected faults (issue 13) against independent truth: wheel slip in the wheels'
// own speeds, a latency spike in when an external command reaches the wheels, a
// removed robot gone from the world and the measurements, an occluded ball not
// measured while the predictor coasts; in vision mode a camera bump seen as the
// detected offset it must cause, a light step and colour drift in the pixels.
// Same seed, same match; records carry the faults.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "common/angle.h"
#include "io/record.h"
#include "match/match.h"
#include "match/runner.h"

namespace sb::match {
namespace {

// Yellow 1 alone (a blue robot far off), the ball in a corner, referee off.
MatchOptions Lone(double s) {
  MatchOptions o;
  o.duration_s = s;
  o.mode = Mode::kTruth;
  o.referee = false;
  o.initial.explicit_robots = true;
  RobotSetup y, b;
  y.id = {TeamColor::kYellow, 1};
  y.pose = {-0.5, 0.0, 0.0};
  b.id = {TeamColor::kBlue, 0};
  b.pose = {0.6, -0.4, 0.0};
  o.initial.robots = {y, b};
  o.initial.ball = BallState{{0.55, 0.45}, {}};
  return o;
}

struct Frames : MatchObserver {
  std::vector<FrameInfo> frames;
  std::vector<WorldState> truth;
  std::vector<cv::Mat> raw;
  bool want = false;
  bool WantsFrames() const override { return want; }
  void OnFrame(const FrameInfo& info) override {
    frames.push_back(info);
    truth.push_back(*info.truth);
    frames.back().truth = nullptr;
    if (want && info.raw_frame) raw.push_back(info.raw_frame->clone());
  }
};

constexpr int kY1 = RobotIndex({TeamColor::kYellow, 1});

// Slip for the whole match (a burst starts at once and lasts): an external command
// held steady, the wheels settle at the slip fraction of it.
TEST(FaultsTest, WheelSlipDeliversTheFractionOfTheCommand) {
  for (const double fraction : {1.0, 0.5, 0.2}) {
    MatchOptions o = Lone(1.0);
    o.faults.slip_burst_per_s = 100.0;  // 3.5 per frame: starts on the first frame
    o.faults.slip_burst_frames = 100000;
    o.faults.slip_fraction = fraction;
    if (fraction == 1.0) o.faults = Faults{};
    MatchRunner r(BuildMatchConfig(o), 5);
    r.SetExternal(TeamColor::kYellow);
    r.SetTeamCommands(TeamColor::kYellow, {{{}, {0.6, 0.6}, {}}});
    while (!r.done()) {
      r.Sense();
      r.Advance();
    }
    const RobotState& y = r.world().robots[kY1];
    EXPECT_NEAR(y.wheel.left_mps, fraction * 0.6, 1e-3) << fraction;
    EXPECT_NEAR(y.wheel.right_mps, fraction * 0.6, 1e-3) << fraction;
    EXPECT_NEAR(std::hypot(y.twist.vx, y.twist.vy), fraction * 0.6, 0.02) << fraction;
  }
}

// A command handed in at frame 10 (tick 350) reaches the wheels after the latency
// (35 ms) plus the spike (70 ms): still at rest after the period ending at tick 455,
// moving after the next.
TEST(FaultsTest, ALatencySpikeDelaysTheCommandByItsLength) {
  for (const int spike : {0, 70}) {
    MatchOptions o = Lone(1.0);
    if (spike > 0) {
      o.faults.latency_spike_per_s = 100.0;
      o.faults.latency_spike_frames = 100000;
      o.faults.latency_spike_ms = spike;
    }
    MatchRunner r(BuildMatchConfig(o), 5);
    r.SetExternal(TeamColor::kYellow);
    std::vector<double> wheel;  // after each period
    for (int k = 0; !r.done(); ++k) {
      if (k == 10) r.SetTeamCommands(TeamColor::kYellow, {{{}, {0.5, 0.5}, {}}});
      r.Sense();
      r.Advance();
      wheel.push_back(r.world().robots[kY1].wheel.left_mps);
    }
    const int first = 10 + (35 + spike) / 35;  // the period whose start the command reaches
    EXPECT_EQ(wheel[first - 1], 0.0) << spike;
    EXPECT_GT(wheel[first], 0.1) << spike;
  }
}

TEST(FaultsTest, ARemovedRobotLeavesThePitchAndTheMeasurements) {
  MatchOptions o;
  o.mode = Mode::kTruth;
  o.duration_s = 4.0;
  o.faults.remove_s[kY1] = 1.0;
  Frames obs;
  const MatchResult res = RunMatch(BuildMatchConfig(o), 7, &obs);
  int after = 0;
  for (std::size_t k = 0; k < obs.frames.size(); ++k) {
    const FrameInfo& f = obs.frames[k];
    EXPECT_EQ(f.removed[kY1], f.time_s >= 1.0);
    if (f.time_s > 1.0 + 1e-9) {  // removed in the ticks after the first removed frame
      ++after;
      EXPECT_FALSE(obs.truth[k].robots[kY1].active);
      EXPECT_FALSE(f.robots_measured[kY1]);
      EXPECT_EQ(f.commands[kY1].left_mps, 0.0);
    } else {
      EXPECT_TRUE(obs.truth[k].robots[kY1].active);
    }
  }
  EXPECT_GT(after, 50);
  o.faults = Faults{};
  EXPECT_NE(RunMatch(BuildMatchConfig(o), 7).final_hash, res.final_hash);
}

// Truth mode: the ball measurement is withheld for exactly the occlusion's frames, and
// the predictor coasts in exactly those (no other drops in this match).
TEST(FaultsTest, AnOccludedBallIsNotMeasuredAndThePredictorCoasts) {
  MatchOptions o;
  o.mode = Mode::kTruth;
  o.duration_s = 3.0;
  o.referee = false;
  Occlusion oc;
  oc.at_s = 1.0;
  oc.frames = 10;
  o.faults.occlusions = {oc};
  // A fixed card that never covers the ball hides nothing.
  Occlusion far;
  far.at_s = 0.0;
  far.frames = 1000;
  far.rect_m = std::array<double, 4>{0.6, 0.5, 0.7, 0.6};
  o.faults.occlusions.push_back(far);
  Frames obs;
  const MatchResult res = RunMatch(BuildMatchConfig(o), 11, &obs);
  int hidden = 0;
  for (const FrameInfo& f : obs.frames) {
    const bool in = f.tick >= 1000 && f.tick < 1000 + 10 * 35;
    EXPECT_EQ(f.occluded, in) << f.tick;
    EXPECT_EQ(!f.ball_measured.has_value(), in) << f.tick;
    EXPECT_EQ(f.ball_coasting, in) << f.tick;
    hidden += in;
  }
  EXPECT_EQ(hidden, 10);
  EXPECT_EQ(res.coasting_frames, 10);
}

// Runs of true values in `on` (a run still open at the end counts): their number and
// whether every closed run was `length` long.
struct Runs {
  int count = 0;
  bool lengths_ok = true;
};
Runs CountRuns(const std::vector<bool>& on, int length) {
  Runs r;
  int run = 0;
  for (std::size_t k = 0; k <= on.size(); ++k) {
    if (k < on.size() && on[k]) {
      ++run;
      continue;
    }
    if (run > 0) {
      ++r.count;
      // A closed run is one burst, or bursts back to back (a multiple of the length).
      if (k < on.size() && run % length != 0) r.lengths_ok = false;
    }
    run = 0;
  }
  return r;
}

// The slip and spike injectors at the settings of scenarios/fault_wheel_slip.yaml and
// fault_latency_spikes.yaml (what their `slip_frames_above: 0` and
// `latency_spike_frames_above: 0` used to show, now with a bound): bursts of the
// configured length and magnitude, starting with probability rate * T in each frame
// outside a burst, i.e. their count within 4 sigma of the binomial mean.
TEST(FaultsTest, SlipAndSpikeBurstsComeAtTheirRateAndLength) {
  MatchOptions o;
  o.mode = Mode::kTruth;
  o.duration_s = 300.0;  // ~8600 frames: 4 sigma is 10 % of the slip count, 25 % of the spikes'
  o.faults.slip_burst_per_s = 1.0;
  o.faults.slip_burst_frames = 8;
  o.faults.slip_fraction = 0.4;
  o.faults.latency_spike_per_s = 1.0;
  o.faults.latency_spike_frames = 6;
  o.faults.latency_spike_ms = 140;
  Frames obs;
  RunMatch(BuildMatchConfig(o), 9, &obs);
  const double p = 1.0 * 1e-3 * o.period_ms;  // start probability per frame
  // Bursts and trials of one burst series: bursts back to back count as one run, and a
  // start can only come outside a burst, so the trials are the frames outside bursts
  // plus one per burst.
  struct Count {
    double bursts = 0.0, trials = 0.0;
  };
  auto count = [](const std::vector<bool>& on, int length, const char* what) {
    const Runs r = CountRuns(on, length);
    EXPECT_TRUE(r.lengths_ok) << what;
    EXPECT_GE(r.count, 1) << what;
    int on_frames = 0;
    for (bool b : on) on_frames += b;
    const int bursts = (on_frames + length - 1) / length;
    return Count{static_cast<double>(bursts), static_cast<double>(on.size() - on_frames + bursts)};
  };
  auto expect_binomial = [p](const Count& c, const char* what) {
    const double mean = p * c.trials, sd = std::sqrt(c.trials * p * (1.0 - p));
    EXPECT_NEAR(c.bursts, mean, 4.0 * sd)
        << what << ": " << c.bursts << " bursts in " << c.trials << " trials";
  };
  std::vector<bool> spike;
  for (const FrameInfo& f : obs.frames) {
    EXPECT_TRUE(f.latency_spike_ms == 0 || f.latency_spike_ms == 140) << f.latency_spike_ms;
    spike.push_back(f.latency_spike_ms > 0);
  }
  expect_binomial(count(spike, 6, "latency spikes"), "latency spikes");
  Count slips;  // pooled over the robots (independent draws)
  for (int i = 0; i < kNumRobots; ++i) {
    std::vector<bool> slip;
    for (const FrameInfo& f : obs.frames) slip.push_back(f.slipping[i]);
    const Count c = count(slip, 8, "wheel slip");
    slips.bursts += c.bursts;
    slips.trials += c.trials;
  }
  expect_binomial(slips, "wheel slip");
  // No injector, no burst.
  o.faults = Faults{};
  o.duration_s = 10.0;
  Frames none;
  RunMatch(BuildMatchConfig(o), 9, &none);
  for (const FrameInfo& f : none.frames) {
    EXPECT_EQ(f.latency_spike_ms, 0);
    for (bool b : f.slipping) EXPECT_FALSE(b);
  }
}

// Every fault at once, twice with one seed: the same match; another seed another one.
TEST(FaultsTest, SameSeedSameMatchWithEveryFault) {
  MatchOptions o;
  o.mode = Mode::kTruth;
  o.duration_s = 20.0;
  Faults& f = o.faults;
  f.drop_burst_per_s = 0.5;
  f.drop_burst_frames = 4;
  f.battery_out_s[RobotIndex({TeamColor::kBlue, 2})] = 12.0;
  f.remove_s[RobotIndex({TeamColor::kYellow, 2})] = 9.0;
  Occlusion oc;
  oc.at_s = 3.0;
  oc.frames = 20;
  f.occlusions = {oc};
  f.slip_burst_per_s = 0.5;
  f.slip_burst_frames = 10;
  f.slip_fraction = 0.3;
  f.latency_spike_per_s = 0.5;
  f.latency_spike_frames = 5;
  f.latency_spike_ms = 105;
  const MatchConfig cfg = BuildMatchConfig(o);
  Frames a_obs, b_obs;
  const MatchResult a = RunMatch(cfg, 21, &a_obs), b = RunMatch(cfg, 21, &b_obs);
  EXPECT_EQ(a.final_hash, b.final_hash);
  EXPECT_EQ(a.coasting_frames, b.coasting_frames);
  ASSERT_EQ(a_obs.frames.size(), b_obs.frames.size());
  int slips = 0, spikes = 0;
  std::vector<bool> slip_a;
  for (std::size_t k = 0; k < a_obs.frames.size(); ++k) {
    EXPECT_EQ(a_obs.frames[k].slipping, b_obs.frames[k].slipping);
    EXPECT_EQ(a_obs.frames[k].latency_spike_ms, b_obs.frames[k].latency_spike_ms);
    for (bool s : a_obs.frames[k].slipping) slips += s;
    spikes += a_obs.frames[k].latency_spike_ms > 0;
    slip_a.push_back(a_obs.frames[k].slipping[0]);
  }
  EXPECT_GT(slips, 0);
  EXPECT_GT(spikes, 0);
  Frames c_obs;
  const MatchResult c = RunMatch(cfg, 22, &c_obs);
  EXPECT_NE(c.final_hash, a.final_hash);
  std::vector<bool> slip_c;
  for (const FrameInfo& fr : c_obs.frames) slip_c.push_back(fr.slipping[0]);
  EXPECT_NE(slip_a, slip_c);
}

// The run record carries the faults (records of different faults are not one run), and
// the coasting count appears only in runs with faults.
TEST(FaultsTest, RecordsCarryTheFaults) {
  MatchOptions o;
  o.mode = Mode::kTruth;
  o.duration_s = 2.0;
  const io::json plain = io::RunJson(o, 1, 1, std::nullopt);
  EXPECT_FALSE(plain.contains("faults"));
  MatchResult r;
  r.coasting_frames = 3;
  EXPECT_FALSE(io::ToJson(io::Record{plain, r}).at("predictor").contains("coasting_frames"));
  o.faults.slip_burst_per_s = 1.0;
  o.faults.slip_burst_frames = 3;
  o.faults.slip_fraction = 0.5;
  const io::json slip = io::RunJson(o, 1, 1, std::nullopt);
  EXPECT_EQ(slip.at("faults").at("slip").at("fraction"), 0.5);
  o.faults.slip_fraction = 0.25;
  EXPECT_NE(io::RunJson(o, 1, 1, std::nullopt), slip);
  CameraBump bump;
  bump.at_s = 2.0;
  bump.du_px = 3.0;
  o.faults.camera_bump = bump;
  LightStep light;
  light.gain = 0.5;
  o.faults.light_step = light;
  o.faults.remove_s[0] = 1.5;
  const io::json all = io::RunJson(o, 1, 1, std::nullopt);
  EXPECT_EQ(all.at("faults").at("camera_bump").at("du_px"), 3.0);
  EXPECT_EQ(all.at("faults").at("light_step").at("gain"), 0.5);
  EXPECT_EQ(all.at("faults").at("remove_s").at("yellow0"), 1.5);
  const io::json rec = io::ToJson(io::Record{all, r});
  EXPECT_EQ(rec.at("predictor").at("coasting_frames"), 3);
  EXPECT_EQ(io::RecordFromJson(rec).result.coasting_frames, 3);
}

#if SB_WITH_OSMESA
// Vision mode, robots and ball at rest (both teams external, idle).
MatchOptions StillVision(double s) {
  MatchOptions o = Lone(s);
  o.mode = Mode::kVision;
  o.initial.ball = BallState{{0.2, -0.25}, {}};
  return o;
}

std::vector<FrameInfo> RunStill(const MatchOptions& o, Frames* obs) {
  MatchRunner r(BuildMatchConfig(o), 4, obs);
  r.SetExternal(TeamColor::kYellow);
  r.SetTeamCommands(TeamColor::kYellow, {});
  r.SetExternal(TeamColor::kBlue);
  r.SetTeamCommands(TeamColor::kBlue, {});
  while (!r.done()) {
    r.Sense();
    r.Advance();
  }
  return obs->frames;
}

// Mean detected-minus-true offset of the robots and ball after time t0.
struct Offset {
  Vec2 robot, ball;
  double heading_deg = 0.0;
};
Offset MeanOffset(const Frames& obs, double t0) {
  Offset o;
  int nr = 0, nb = 0;
  for (std::size_t k = 0; k < obs.frames.size(); ++k) {
    const FrameInfo& f = obs.frames[k];
    if (f.time_s < t0) continue;
    for (int i = 0; i < kNumRobots; ++i) {
      if (!f.robots_measured[i] || !obs.truth[k].robots[i].active) continue;
      const Pose2& m = *f.robots_measured[i];
      const Pose2& t = obs.truth[k].robots[i].pose;
      o.robot = o.robot + Vec2{m.x - t.x, m.y - t.y};
      o.heading_deg += RadToDeg(WrapAngle(m.theta - t.theta));
      ++nr;
    }
    if (f.ball_measured) {
      o.ball = o.ball + (*f.ball_measured - obs.truth[k].ball.pos);
      ++nb;
    }
  }
  EXPECT_GT(nr, 10);
  EXPECT_GT(nb, 5);
  o.robot = (1.0 / std::max(1, nr)) * o.robot;
  o.ball = (1.0 / std::max(1, nb)) * o.ball;
  o.heading_deg /= std::max(1, nr);
  return o;
}

// The picture moved (du, dv) px, the calibration kept: every detection moves by the
// camera's displacement, (du, -dv) px at the field plane (3.03 mm a pixel from 2 m).
TEST(FaultsVisionTest, ACameraBumpOffsetsDetectionsByTheBump) {
  MatchOptions o = StillVision(1.0);
  CameraBump b;
  b.at_s = 0.5;
  b.du_px = 6.0;
  b.dv_px = -3.0;
  o.faults.camera_bump = b;
  Frames obs;
  RunStill(o, &obs);
  const camera::CameraModel m = camera::CameraModel{};
  const double mm = m.position.z / (0.5 * m.height_px / std::tan(DegToRad(0.5 * m.fov_y_deg)));
  const Offset before = MeanOffset(obs, 0.0), after = MeanOffset(obs, 0.5);
  (void)before;
  EXPECT_NEAR(after.robot.x, 6.0 * mm, 0.0015);
  EXPECT_NEAR(after.robot.y, 3.0 * mm, 0.0015);
  EXPECT_NEAR(after.ball.x, 6.0 * mm, 0.002);
  EXPECT_NEAR(after.ball.y, 3.0 * mm, 0.002);
  EXPECT_NEAR(after.heading_deg, 0.0, 0.5);
  int steps = 0;
  for (const FrameInfo& f : obs.frames) steps += f.camera_step;
  EXPECT_EQ(steps, 1);
  // A turn of the camera about the vertical turns the detected headings the other way.
  o.faults.camera_bump->du_px = 0.0;
  o.faults.camera_bump->dv_px = 0.0;
  o.faults.camera_bump->rot_deg = 3.0;
  Frames turned;
  RunStill(o, &turned);
  EXPECT_NEAR(MeanOffset(turned, 0.5).heading_deg, -3.0, 0.5);
}

// The ball under a card that follows it: no detection and the predictor coasting in
// exactly those frames, found again on the first frame after.
TEST(FaultsVisionTest, AnOccludedBallIsNotDetectedAndThePredictorCoasts) {
  MatchOptions o = StillVision(1.2);
  Occlusion oc;
  oc.at_s = 0.5;
  oc.frames = 8;
  o.faults.occlusions = {oc};
  Frames obs;
  RunStill(o, &obs);
  int hidden = 0;
  for (const FrameInfo& f : obs.frames) {
    const bool in = f.tick >= 500 && f.tick < 500 + 8 * 35;
    EXPECT_EQ(f.occluded, in);
    EXPECT_EQ(!f.ball_measured.has_value(), in) << f.tick;
    EXPECT_EQ(f.ball_coasting, in) << f.tick;
    hidden += in;
  }
  EXPECT_EQ(hidden, 8);
}

// Light step and colour drift against the undisturbed frames of the same seed: a gain
// of g gives g times each pixel (to rounding), a hue drift turns the ball's hue.
TEST(FaultsVisionTest, LightStepAndColourDriftChangeThePixelsAsConfigured) {
  MatchOptions o = StillVision(0.7);
  Frames clean;
  clean.want = true;
  RunStill(o, &clean);
  MatchOptions d = o;
  ColorDrift drift;
  drift.gain_per_min = -10.0;  // gain 1 - t / 6: 0.9 at 0.6 s
  d.faults.color_drift = drift;
  Frames drifted;
  drifted.want = true;
  RunStill(d, &drifted);
  ASSERT_EQ(clean.raw.size(), drifted.raw.size());
  const std::size_t k = clean.raw.size() - 3;
  const double g = 1.0 - clean.frames[k].time_s / 6.0;
  cv::Mat expect;
  clean.raw[k].convertTo(expect, CV_32FC3, g);
  cv::Mat got;
  drifted.raw[k].convertTo(got, CV_32FC3);
  double worst = 0.0;
  const cv::Mat diff = cv::abs(got - expect);
  cv::minMaxLoc(diff.reshape(1), nullptr, &worst);
  EXPECT_LE(worst, 1.0);

  d.faults.color_drift->gain_per_min = 0.0;
  d.faults.color_drift->hue_deg_per_min = 360.0;  // 3.6 degrees at 0.6 s
  Frames hue;
  hue.want = true;
  RunStill(d, &hue);
  const cv::Point2d px = camera::ProjectPoint(camera::CameraModel{}, {0.2, -0.25, 0.0});
  const auto hue_at = [&](const cv::Mat& img) {
    cv::Mat patch = img(cv::Rect(static_cast<int>(px.x) - 2, static_cast<int>(px.y) - 2, 5, 5));
    cv::Mat mean(1, 1, CV_8UC3, cv::mean(patch)), hsv;
    cv::Mat f;
    mean.convertTo(f, CV_32FC3, 1.0 / 255.0);
    cv::cvtColor(f, hsv, cv::COLOR_BGR2HSV);  // float: hue in degrees
    return static_cast<double>(hsv.at<cv::Vec3f>(0, 0)[0]);
  };
  EXPECT_NEAR(hue_at(hue.raw[k]) - hue_at(clean.raw[k]), 360.0 * clean.frames[k].time_s / 60.0,
              1.5);

  MatchOptions l = o;
  LightStep step;
  step.at_s = 0.3;
  step.gain = 0.5;
  l.faults.light_step = step;
  Frames lit;
  lit.want = true;
  RunStill(l, &lit);
  const double ratio = cv::mean(lit.raw[k])[1] / cv::mean(clean.raw[k])[1];
  EXPECT_GT(ratio, 0.45);
  EXPECT_LT(ratio, 0.65);
  EXPECT_EQ(cv::mean(lit.raw[2])[1], cv::mean(clean.raw[2])[1]);  // before the step
  int found = 0;
  for (const FrameInfo& f : lit.frames) found += f.ball_measured.has_value();
  EXPECT_EQ(found, static_cast<int>(lit.frames.size()));
}
#endif

}  // namespace
}  // namespace sb::match
