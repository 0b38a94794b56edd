#include "match/match.h"

#include "match/runner.h"

#include <chrono>
#include <cmath>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "common/angle.h"
#include "common/rng.h"
#include "controller/fuzzy.h"
#if SB_WITH_OSMESA
#include "sim/camera/renderer.h"
#endif
#include "match/latency_queue.h"
#include "match/metrics.h"
#include "vision/calibration.h"
#include "vision/pipeline.h"
#include "vision/predict/robot_filter.h"

namespace sb::match {
namespace {

using Commands = std::array<WheelCommand, kNumRobots>;

// The vision half of the loop: renderer, calibration and pipeline.
struct VisionStage {
#if SB_WITH_OSMESA
  explicit VisionStage(const MatchConfig& cfg, std::uint64_t seed)
      : assets(cfg.assets ? cfg.assets->Get(cfg) : BuildVisionAssets(cfg)),
        renderer(cfg.camera, Derive(seed, kCameraSeedStream), assets->scene),
        pipeline(cfg.vision, assets->calibration, assets->colors) {}

  // A light step or a camera bump: the faulted camera's renderer with the same seed (so
  // the same noise); the pipeline keeps the calibration of the camera it was given.
  void SetCamera(const MatchConfig& cfg, const camera::CameraConfig& cam, std::uint64_t seed) {
    MatchConfig c = cfg;
    c.camera = cam;
    const auto a = cfg.assets ? cfg.assets->Get(c) : BuildVisionAssets(c);
    renderer = camera::Renderer(cam, Derive(seed, kCameraSeedStream), a->scene);
  }

  std::shared_ptr<const VisionAssets> assets;
  camera::Renderer renderer;
  vision::VisionPipeline pipeline;
#else
  // Built without the camera: vision mode is refused before any member is built, so
  // the members exist only for the loop to compile.
  [[noreturn]] static vision::VisionPipeline Refuse() {
    throw std::invalid_argument(
        "mode vision: built without OSMesa (SB_WITH_OSMESA=OFF); use --mode truth");
  }
  struct NoRenderer {
    camera::Frame Render(const WorldState&) { return {}; }
    camera::Frame RenderWindows(const WorldState&, const std::vector<cv::Rect>&) { return {}; }
  };
  explicit VisionStage(const MatchConfig&, std::uint64_t) : pipeline(Refuse()) {}
  void SetCamera(const MatchConfig&, const camera::CameraConfig&, std::uint64_t) {}

  NoRenderer renderer;
  vision::VisionPipeline pipeline;
#endif
};

std::int64_t SecondsToTicks(double s) { return static_cast<std::int64_t>(std::llround(s * 1e3)); }

// Colour drift at time t: the hue turned about the grey axis and a gain, one 3 x 3 map of
// RGB (Rodrigues' rotation about (1, 1, 1) / sqrt 3), applied to BGR.
void ApplyColorDrift(cv::Mat& bgr, const ColorDrift& d, double t) {
  const double a = DegToRad(d.hue_deg_per_min * t / 60.0);
  const double g = std::max(0.0, 1.0 + d.gain_per_min * t / 60.0);
  const double c = std::cos(a), s = std::sin(a), k = (1.0 - c) / 3.0, q = s / std::sqrt(3.0);
  const double rgb[3][3] = {{c + k, k - q, k + q}, {k + q, c + k, k - q}, {k - q, k + q, c + k}};
  // BGR index i is RGB index 2 - i.
  cv::Matx33f m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m(i, j) = static_cast<float>(g * rgb[2 - i][2 - j]);
  }
  cv::transform(bgr, bgr, m);
}

}  // namespace

camera::CameraConfig FaultedCamera(const MatchConfig& config, double t) {
  camera::CameraConfig c = config.camera;
  const Faults& f = config.options.faults;
  if (f.light_step && t >= f.light_step->at_s) {
    c.imperfections.light_gain = std::min(4.0, c.imperfections.light_gain * f.light_step->gain);
  }
  if (f.camera_bump && t >= f.camera_bump->at_s) {
    const CameraBump& b = *f.camera_bump;
    // A picture shift of n px at the field plane under the camera moves the camera by
    // n * height / f_px the other way (u along world +x, v along world -y).
    const double f_px = 0.5 * c.model.height_px / std::tan(DegToRad(0.5 * c.model.fov_y_deg));
    const double m_per_px = c.model.position.z / f_px;
    c.model.position.x -= b.du_px * m_per_px;
    c.model.position.y += b.dv_px * m_per_px;
    c.model.yaw_deg += b.rot_deg;
  }
  return c;
}

MatchConfig BuildMatchConfig(const MatchOptions& o) {
  Validate(o);
  MatchConfig c;
  c.options = o;
  const double period_s = 1e-3 * o.period_ms;
  // Referee timing follows the match length.
  auto& ref = c.sim.referee;
  ref.enabled = o.referee;
  ref.two_halves = o.two_halves;
  const std::int64_t total = SecondsToTicks(o.duration_s);
  ref.half_ticks = o.two_halves ? std::max<std::int64_t>(1, total / 2) : total;
  ref.switch_sides_at_half = o.switch_sides_at_half;
  if (o.stuck_s) ref.stuck_ticks = std::max<std::int64_t>(1, SecondsToTicks(*o.stuck_s));
  c.sim.Validate();
  // One geometry everywhere.
  c.camera.field = c.sim.field;
  c.camera.robot = c.sim.robot;
  c.camera.ball = c.sim.ball;
  c.camera.patterns = o.patterns;
  ApplyCameraOverrides(o.camera, &c.camera);
  const auto& im = c.camera.imperfections;
  c.vision.ball = c.sim.ball;
  c.vision.period_s = period_s;
  c.vision.exposure_s = std::max(c.vision.exposure_s, im.exposure_s);
  c.vision.patterns = c.camera.patterns;
  c.predictor.field = c.sim.field;
  c.predictor.ball = c.sim.ball;
  c.strategy.robot = c.sim.robot;
  c.strategy.ball = c.sim.ball;
  c.strategy.max_wheel_speed_mps = c.sim.robot.max_wheel_speed_mps;
  c.limits.max_wheel_speed_mps = c.sim.robot.max_wheel_speed_mps;
  // Patterns against the physics (their footprint and ball) in either mode, so a
  // truth-mode record never names a pattern its robots could not carry.
  c.camera.Validate();
  c.vision.Validate();
  return c;
}

WorldState InitialWorld(const MatchConfig& config) {
  const InitialState& init = config.options.initial;
  WorldState w =
      sim::KickoffState(config.sim, init.kicking_team, config.options.yellow_defends_left);
  if (init.explicit_robots) {
    for (auto& r : w.robots) {
      r.active = false;
      r.twist = {};
      r.wheel = {};
    }
  }
  for (const RobotSetup& s : init.robots) {
    RobotState& r = w.robot(s.id);
    r.active = s.active;
    r.pose = s.pose;
    r.pose.theta = WrapAngle(s.pose.theta);
    r.twist = s.twist;
    // Wheels consistent with the body's forward speed and turn rate.
    const double fwd = s.twist.vx * std::cos(r.pose.theta) + s.twist.vy * std::sin(r.pose.theta);
    const double half_track = 0.5 * config.sim.robot.wheel_track_m;
    r.wheel = {fwd - s.twist.omega * half_track, fwd + s.twist.omega * half_track};
  }
  if (init.ball) w.ball = *init.ball;
  w.tick = 0;
  return w;
}

struct MatchRunner::Impl {
  Impl(const MatchConfig& config, std::uint64_t seed_, MatchObserver* obs_)
      : cfg(config),
        o(cfg.options),
        seed(seed_),
        observer(obs_),
        sim(cfg.sim),
        noise_rng(Derive(seed, kTruthNoiseSeedStream)),
        fault_rng(Derive(seed, kFaultSeedStream)),
        slip_rng(Derive(seed, kSlipSeedStream)),
        latency_rng(Derive(seed, kLatencySeedStream)),
        queue(Commands{}),
        shots(cfg.sim.field, cfg.sim.ball) {
    Validate(o);
    vision_mode = o.mode == Mode::kVision;
    sim.SetState(InitialWorld(cfg));
    if (vision_mode) vis = std::make_unique<VisionStage>(cfg, seed);
    predictor = predict::MakeBallPredictor(o.predictor, cfg.predictor);
    filters.assign(kNumRobots, predict::RobotFilter());
    strategies[0] = std::make_unique<controller::TeamStrategy>(
        cfg.strategy, Motion(TeamColor::kYellow, o.yellow_controller));
    strategies[1] = std::make_unique<controller::TeamStrategy>(
        cfg.strategy, Motion(TeamColor::kBlue, o.blue_controller));
    // Goalkeeper ablation: another controller for id 0 while it keeps goal / clears.
    if (o.yellow_keeper_controller) {
      keeper_motion[0] = Motion(TeamColor::kYellow, *o.yellow_keeper_controller);
    }
    if (o.blue_keeper_controller)
      keeper_motion[1] = Motion(TeamColor::kBlue, *o.blue_keeper_controller);
    // Robots driven straight to a pose (scenarios) instead of by the strategy.
    for (const RobotSetup& s : o.initial.robots) {
      if (!s.goto_target) continue;
      const int i = RobotIndex(s.id);
      goto_target[i] = s.goto_target;
      goto_motion[i] =
          Motion(s.id.team, s.controller ? *s.controller
                                         : (s.id.team == TeamColor::kYellow ? o.yellow_controller
                                                                            : o.blue_controller));
    }
    period = o.period_ms;
    latency = o.latency_ms;
    latency_s = 1e-3 * static_cast<double>(latency);
    end_tick = SecondsToTicks(o.duration_s);
    ball_r = cfg.sim.ball.radius_m;
    const WorldState& w = sim.state();
    res.seed = seed;
    res.duration_s = o.duration_s;
    res.mode = o.mode;
    res.home.controller = o.yellow_controller;
    res.home.color = TeamColor::kYellow;
    res.home.attack_sign = AttackSign(w, TeamColor::kYellow);
    res.away.controller = o.blue_controller;
    res.away.color = TeamColor::kBlue;
    res.away.attack_sign = AttackSign(w, TeamColor::kBlue);
    res.half_kickoffs.push_back(w.first_kickoff);
    want_frames = observer && observer->WantsFrames();
    camera_now = cfg.camera;
  }

  // Motion controllers per team and kind, with the team's gains and rule base
  // (shared by the team's robots that use them).
  std::shared_ptr<const controller::MotionController> Motion(TeamColor team, ControllerKind kind) {
    auto& m = motions[{static_cast<int>(team), kind}];
    if (!m) {
      const ControllerSettings& s = o.settings[static_cast<int>(team)];
      m = controller::MakeMotionController(kind, cfg.limits, s.rules ? &*s.rules : nullptr, s.gains,
                                           s.arrival);
    }
    return m;
  }

  // The predictor's error: the ball it predicts for now + latency (what the
  // controllers act on) against the true ball at that tick. At latency 0 that is
  // the filter's estimate against the truth at the capture tick.
  void ScorePredictions(std::int64_t now) {
    const WorldState& w = sim.state();
    while (!pending_pred.empty() && pending_pred.front().first <= now) {
      if (pending_pred.front().first == now) {
        pred_err.push_back(1e3 * Norm(pending_pred.front().second - w.ball.pos));
      }
      pending_pred.pop_front();
    }
  }

  // Filters forget the past; `event` tells the observers (referee restarts).
  void Restart(double t, bool kickoff, bool event) {
    predictor->Reset();
    for (auto& f : filters) f.Reset();
    if (vis) vis->pipeline.Reset();
    pending_pred.clear();
    shots.OnRestart();
    if (observer && event) observer->OnRestart(t, kickoff);
  }

  void Sense();
  PeriodEvents Advance();

  const MatchConfig cfg;  // a copy: the runner may outlive the caller's config
  const MatchOptions& o;
  std::uint64_t seed;
  MatchObserver* observer;
  bool vision_mode = false;
  sim::Sim sim;
  std::unique_ptr<VisionStage> vis;
  std::unique_ptr<predict::BallPredictor> predictor;
  std::vector<predict::RobotFilter> filters;
  std::map<std::pair<int, ControllerKind>, std::shared_ptr<const controller::MotionController>>
      motions;
  std::array<std::unique_ptr<controller::TeamStrategy>, 2> strategies;
  std::array<controller::TeamState, 2> team_state{};
  std::array<std::shared_ptr<const controller::MotionController>, 2> keeper_motion{};
  std::array<std::optional<Pose2>, kNumRobots> goto_target{};
  std::array<std::shared_ptr<const controller::MotionController>, kNumRobots> goto_motion{};
  std::array<bool, 2> external{};
  Commands external_cmds{};
  Rng noise_rng;
  Rng fault_rng;
  Rng slip_rng;
  Rng latency_rng;
  int burst_left = 0;                       // frames still to drop in the current injected burst
  std::array<int, kNumRobots> slip_left{};  // frames still to slip, per robot
  std::array<bool, kNumRobots> slip_now{};  // slipping in this period's physics ticks
  int spike_left = 0;                       // frames still delayed by the current spike
  int spike_ms = 0;                         // this frame's extra command latency
  std::int64_t last_apply = INT64_MIN;      // the queue's last apply tick
  int camera_state = 0;                     // light step (1) and bump (2) in force
  camera::CameraConfig camera_now;          // the camera as the faults leave it
  std::vector<std::array<Vec2, 4>> cards;   // occluders drawn this frame (world corners)
  LatencyQueue<Commands> queue;
  ShotCounter shots;
  std::int64_t period = 0, latency = 0, end_tick = 0;
  double latency_s = 0.0, ball_r = 0.0;
  std::deque<std::pair<std::int64_t, Vec2>> pending_pred;
  std::vector<double> pred_err;
  MatchResult res;
  std::vector<double> ball_err, robot_err, heading_err;
  int processed = 0, ball_found = 0, window_hits = 0, windowed = 0;
  std::int64_t robot_slots = 0, robots_found = 0;  // active robots in processed frames, found
  double vision_ms = 0.0;
  bool want_frames = false;  // the observer wants some camera frames
  // This period, between Sense and Advance.
  bool sensed = false;
  bool frame_wanted = false;  // ... and this one (windowed rendering is off for it)
  FrameInfo info;
  cv::Mat overlay;
  cv::Mat raw;  // the camera frame as the vision saw it (only when frame_wanted)
  controller::Observation obs;
  Commands cmds{};
  Estimates est;

  bool BatteryOut(int i, double t) const {
    const auto& at = o.faults.battery_out_s[i];
    return at && t >= *at;
  }
  bool Removed(int i, double t) const {
    const auto& at = o.faults.remove_s[i];
    return at && t >= *at;
  }
  // An occlusion lasts `frames` control frames from the first at or after at_s.
  bool OcclusionActive(std::int64_t tick, const Occlusion& oc) const {
    const std::int64_t start = SecondsToTicks(oc.at_s);
    return tick >= start && tick < start + static_cast<std::int64_t>(oc.frames) * period;
  }
  // The faults that change the picture: colour drift and occluder cards, drawn on a copy
  // (never into the renderer's buffer).
  void Disturb(camera::Frame& frame, double t) const {
    const auto& drift = o.faults.color_drift;
    if (frame.dropped || (!drift && cards.empty())) return;
    cv::Mat img = frame.bgr.clone();
    if (drift) ApplyColorDrift(img, *drift, t);
    for (const auto& card : cards) {
      std::vector<cv::Point> poly;
      for (const Vec2& c : card) {
        const cv::Point2d p = camera::ProjectPoint(camera_now.model, {c.x, c.y, 2.0 * ball_r});
        poly.emplace_back(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
      }
      cv::fillConvexPoly(img, poly, cv::Scalar(128, 128, 128));
    }
    frame.bgr = img;
  }
};

void MatchRunner::Impl::Sense() {
  // Once per period: a second call before Advance (serve in a stoppage, where the
  // world is frozen) would fuse the same instant again at dt = 0 and count its
  // samples and fault draws twice. The first call's estimates and commands stand.
  if (sensed) return;
  const WorldState& w = sim.state();
  const std::int64_t tick = w.tick;
  const double t = TickToSeconds(tick);
  info = FrameInfo{};
  info.tick = tick;
  info.time_s = t;
  info.truth = &w;
  frame_wanted = want_frames && observer->WantsFrameAt(t);
  // Injected faults: a burst starts with probability rate * T per frame (one draw per
  // frame, so the stream does not depend on the state); battery-out flags.
  const Faults& faults = o.faults;
  if (faults.drop_burst_per_s > 0.0) {
    const bool start = Uniform(fault_rng, 0.0, 1.0) < faults.drop_burst_per_s * 1e-3 * period;
    if (burst_left == 0 && start) burst_left = faults.drop_burst_frames;
  }
  info.burst_dropped = burst_left > 0;
  if (burst_left > 0) --burst_left;
  for (int i = 0; i < kNumRobots; ++i) {
    info.battery_out[i] = BatteryOut(i, t);
    info.removed[i] = Removed(i, t);
  }
  // Slip bursts (per robot) and latency spikes: the same draws every frame, each on its
  // own stream, so one fault's timing does not depend on the others or on the state.
  if (faults.slip_burst_per_s > 0.0) {
    for (int i = 0; i < kNumRobots; ++i) {
      const bool start = Uniform(slip_rng, 0.0, 1.0) < faults.slip_burst_per_s * 1e-3 * period;
      if (slip_left[i] == 0 && start) slip_left[i] = faults.slip_burst_frames;
      slip_now[i] = slip_left[i] > 0;
      if (slip_left[i] > 0) --slip_left[i];
    }
  }
  info.slipping = slip_now;
  spike_ms = 0;
  if (faults.latency_spike_per_s > 0.0) {
    const bool start = Uniform(latency_rng, 0.0, 1.0) < faults.latency_spike_per_s * 1e-3 * period;
    if (spike_left == 0 && start) spike_left = faults.latency_spike_frames;
    if (spike_left > 0) {
      spike_ms = faults.latency_spike_ms;
      --spike_left;
    }
  }
  info.latency_spike_ms = spike_ms;
  // Occluders: a fixed card hides the ball while the whole ball is under it; a card that
  // follows the ball always does.
  cards.clear();
  for (const Occlusion& oc : faults.occlusions) {
    if (!OcclusionActive(tick, oc)) continue;
    if (oc.rect_m) {
      const auto& r = *oc.rect_m;
      cards.push_back({Vec2{r[0], r[1]}, Vec2{r[2], r[1]}, Vec2{r[2], r[3]}, Vec2{r[0], r[3]}});
      // Hidden: the whole ball under the card, with a margin for its motion blur.
      const double m = 1.25 * ball_r;
      if (w.ball.pos.x >= r[0] + m && w.ball.pos.x <= r[2] - m && w.ball.pos.y >= r[1] + m &&
          w.ball.pos.y <= r[3] - m) {
        info.occluded = true;
      }
    } else {
      const double h = 2.5 * ball_r;  // the card's half side: the ball and its blur
      const Vec2 b = w.ball.pos;
      cards.push_back({Vec2{b.x - h, b.y - h}, Vec2{b.x + h, b.y - h}, Vec2{b.x + h, b.y + h},
                       Vec2{b.x - h, b.y + h}});
      info.occluded = true;
    }
  }
  // Light step and camera bump: the renderer changes, the calibration stays.
  if (vision_mode && (faults.light_step || faults.camera_bump)) {
    const int state = (faults.light_step && t >= faults.light_step->at_s ? 1 : 0) |
                      (faults.camera_bump && t >= faults.camera_bump->at_s ? 2 : 0);
    if (state != camera_state) {
      camera_state = state;
      camera_now = FaultedCamera(cfg, t);
      vis->SetCamera(cfg, camera_now, seed);
      info.camera_step = true;
    }
  }

  // 1. Measure: a camera frame through the vision pipeline, or noisy truth.
  overlay.release();
  raw.release();
  std::optional<vision::Detections> det;
  if (vision_mode) {
    std::optional<cv::Point2d> hint;
    if (predictor->initialized()) {
      const BallState p = predictor->PredictAt(t);
      hint = vis->pipeline.calibration().WorldToImage({p.pos.x, p.pos.y, ball_r});
    }
    // Tracking: render only what the vision will look at; a search that needs
    // more (lost, re-acquiring) gets the full frame, whose pixels are the same.
    const auto windows =
        cfg.windowed_render && !frame_wanted ? vis->pipeline.PlannedWindows(hint) : std::nullopt;
    camera::Frame frame =
        windows ? vis->renderer.RenderWindows(w, *windows) : vis->renderer.Render(w);
    // An injected burst drops a rendered frame, so the renderer's stream stays as without it.
    if (info.burst_dropped) frame.dropped = true;
    Disturb(frame, t);
    if (!frame.dropped) {
      det = vis->pipeline.Process(frame.bgr, t, hint, &frame.valid);
      if (det->incomplete) {
        frame = vis->renderer.Render(w);
        Disturb(frame, t);
        det = vis->pipeline.Process(frame.bgr, t, hint);
      } else if (windows) {
        ++windowed;
      }
      vision_ms += det->elapsed_ms;
      info.measured = true;
      if (det->ball.found) info.ball_measured = det->ball.world;
      for (int i = 0; i < kNumRobots; ++i) {
        if (det->robots[i].found) info.robots_measured[i] = det->robots[i].pose;
      }
      if (frame_wanted) {
        raw = frame.bgr.clone();  // the renderer may reuse its buffer
        overlay = frame.bgr.clone();
        // Windows and marks only: the recorder lays out the labels.
        vis->pipeline.DrawOverlay(overlay, *det, /*text=*/false);
        info.pixels.ball_full_frame = det->ball.fallback;
      }
    } else {
      ++res.vision.frames_dropped;
    }
  } else {
    // Same number of draws every frame, so the stream does not depend on the state.
    const bool dropped = Uniform(noise_rng, 0.0, 1.0) < o.truth_noise.drop_rate;
    const double s = o.truth_noise.pos_sigma_m, sh = o.truth_noise.heading_sigma_rad;
    const double bx = Gaussian(noise_rng) * s, by = Gaussian(noise_rng) * s;
    std::array<Pose2, kNumRobots> rn{};
    for (auto& n : rn)
      n = {Gaussian(noise_rng) * s, Gaussian(noise_rng) * s, Gaussian(noise_rng) * sh};
    if (!dropped && !info.burst_dropped) {
      info.measured = true;
      if (!info.occluded) info.ball_measured = Vec2{w.ball.pos.x + bx, w.ball.pos.y + by};
      for (int i = 0; i < kNumRobots; ++i) {
        const RobotState& r = w.robots[i];
        if (!r.active) continue;
        info.robots_measured[i] =
            Pose2{r.pose.x + rn[i].x, r.pose.y + rn[i].y, WrapAngle(r.pose.theta + rn[i].theta)};
      }
    } else {
      ++res.vision.frames_dropped;
    }
  }

  // 2. Vision error against the ground truth at the capture tick.
  if (info.measured) {
    ++processed;
    if (info.ball_measured) {
      ++ball_found;
      ball_err.push_back(1e3 * Norm(*info.ball_measured - w.ball.pos));
      if (det && !det->ball.fallback) ++window_hits;
    }
    for (int i = 0; i < kNumRobots; ++i) {
      if (w.robots[i].active) ++robot_slots;
      if (!info.robots_measured[i] || !w.robots[i].active) continue;
      ++robots_found;
      const Pose2& m = *info.robots_measured[i];
      const Pose2& p = w.robots[i].pose;
      robot_err.push_back(1e3 * std::hypot(m.x - p.x, m.y - p.y));
      heading_err.push_back(std::fabs(RadToDeg(WrapAngle(m.theta - p.theta))));
    }
  }

  // 3. Predictors, with the capture time.
  predictor->Update(info.ball_measured, t);
  info.ball_coasting = predictor->coasting();
  if (info.ball_coasting) ++res.coasting_frames;
  for (int i = 0; i < kNumRobots; ++i) filters[i].Update(info.robots_measured[i], t);
  if (predictor->initialized()) {
    pending_pred.emplace_back(tick + latency, predictor->PredictAt(t + latency_s).pos);
    ScorePredictions(tick);  // latency 0: scored against the capture tick
  }
  est = Estimates{};
  est.tick = tick;
  est.measured = info.measured;
  if (predictor->initialized()) est.ball = predictor->Estimate();
  est.ball_coasting = info.ball_coasting;
  for (int i = 0; i < kNumRobots; ++i) {
    if (!filters[i].initialized()) continue;
    RobotState r;
    r.pose = filters[i].PredictAt(t);
    r.twist = filters[i].twist();
    est.robots[i] = r;
  }

  // 4. Observations at now + latency, and the built-in teams' commands.
  const double t_act = t + latency_s;
  obs = controller::Observation{};
  obs.time_s = t_act;
  obs.field = cfg.sim.field;
  obs.forecast_dt_s = 1e-3 * static_cast<double>(period);
  for (int i = 0; i < kNumRobots; ++i) {
    auto& e = obs.robots[i];
    e.valid = filters[i].initialized();
    if (e.valid) {
      e.pose = filters[i].PredictAt(t_act);
      e.twist = filters[i].twist();
    }
  }
  if (predictor->initialized()) {
    const BallState b = predictor->PredictAt(t_act);
    obs.ball = {b.pos, b.vel, true};
    obs.ball_forecast = predict::Forecast(*predictor, t_act, obs.forecast_dt_s, o.forecast_steps);
  }
  info.ball_estimate = predictor->Estimate();
  info.ball_predicted = obs.ball.pos;
  info.ball_forecast = obs.ball_forecast;

  cmds = Commands{};
  for (int team = 0; team < 2; ++team) {
    if (external[team]) {
      for (int id = 0; id < kRobotsPerTeam; ++id) {
        info.phases[team * kRobotsPerTeam + id] = "external";  // commands: Advance
      }
      continue;
    }
    obs.team = static_cast<TeamColor>(team);
    obs.attack_sign = AttackSign(w, obs.team);
    const auto out = strategies[team]->Update(obs, &team_state[team]);
    for (int id = 0; id < kRobotsPerTeam; ++id) {
      const int i = team * kRobotsPerTeam + id;
      cmds[i] = out[id];
      const auto& intent = team_state[team].intents[id];
      if (id == 0 && keeper_motion[team] && obs.robots[i].valid &&
          (intent.phase == controller::Phase::kGoalkeep ||
           intent.phase == controller::Phase::kClear)) {
        cmds[i] = keeper_motion[team]->Drive(obs.robots[i].pose, intent.target);
      }
      info.targets[i] = team_state[team].intents[id].target;
      info.phases[i] = controller::PhaseName(team_state[team].intents[id].phase);
    }
  }
  for (int i = 0; i < kNumRobots; ++i) {
    // An external team's robots are driven by its software, not by goto targets.
    if (external[i / kRobotsPerTeam]) continue;
    if (goto_target[i] && obs.robots[i].valid) {
      cmds[i] = goto_motion[i]->Drive(obs.robots[i].pose, *goto_target[i]);
      info.targets[i] = *goto_target[i];
      info.phases[i] = "goto";
    } else if (goto_target[i]) {
      cmds[i] = {};
    }
  }
  sensed = true;
}

PeriodEvents MatchRunner::Impl::Advance() {
  const WorldState& w = sim.state();
  const std::int64_t tick = w.tick;
  for (int i = 0; i < kNumRobots; ++i) {
    if (external[i / kRobotsPerTeam]) cmds[i] = external_cmds[i];
    if (!w.robots[i].active) cmds[i] = {};
  }
  info.commands = cmds;
  // A latency spike delays this frame's commands; when it ends, later commands do not
  // overtake earlier ones (they apply together, the newest winning).
  const std::int64_t apply = std::max(tick + latency + spike_ms, last_apply);
  last_apply = apply;
  queue.Push(apply, cmds);
  shots.OnFrame(w, info.time_s);
  ++res.frames;

  if (observer) {
    if (frame_wanted && !overlay.empty()) {
      // Where the predicted ball, the targets and the robots' labels go.
      const auto& cal = vis->pipeline.calibration();
      if (obs.ball.valid) {
        info.pixels.ball_predicted = cal.WorldToImage({obs.ball.pos.x, obs.ball.pos.y, ball_r});
      }
      for (int i = 0; i < kNumRobots; ++i) {
        if (!w.robots[i].active) continue;
        info.pixels.targets[i] = cal.WorldToImage({info.targets[i].x, info.targets[i].y, 0.0});
        if (info.robots_measured[i]) {
          info.pixels.robots[i] = cal.WorldToImage(
              {info.robots_measured[i]->x, info.robots_measured[i]->y, cfg.sim.robot.size_m});
        }
      }
      info.frame = &overlay;
      info.raw_frame = &raw;
    }
    observer->OnFrame(info);
  }
  sensed = false;

  // 5. Physics: one period of 1 ms ticks with the commands in force.
  PeriodEvents events;
  for (std::int64_t k = 0; k < period && w.tick < end_tick; ++k) {
    const Vec2 ball_before = w.ball.pos;
    // Battery out acts on the physics tick: commands already queued get no power either.
    Commands drive = queue.At(w.tick);
    const double ts = TickToSeconds(w.tick);
    for (int i = 0; i < kNumRobots; ++i) {
      if (w.robots[i].active && Removed(i, ts)) {
        sim.RemoveRobot(i);
        filters[i].Reset();  // its team no longer sees it
      }
      if (BatteryOut(i, ts)) {
        drive[i] = {};
      } else if (slip_now[i]) {
        // Slip: the wheels deliver only a share of the commanded speed.
        drive[i].left_mps *= o.faults.slip_fraction;
        drive[i].right_mps *= o.faults.slip_fraction;
      }
    }
    const sim::StepEvents ev = sim.Step(drive);
    const double te = TickToSeconds(w.tick);
    if (ev.goal_for) {
      res.goals.push_back({te, *ev.goal_for, ball_before});
      events.goal_for = ev.goal_for;
      if (observer) observer->OnGoal(te, *ev.goal_for, ball_before);
    }
    if (ev.half_time) {
      res.half_kickoffs.push_back(Opponent(w.first_kickoff));
      events.half_time = true;
    }
    if (ev.kickoff || ev.half_time) {
      ++res.kickoffs;
      events.kickoff = true;
      Restart(te, true, true);
    } else if (ev.free_ball) {
      ++res.free_balls;
      events.free_ball = true;
      Restart(te, false, true);
    }
    ScorePredictions(w.tick);
  }
  return events;
}

MatchRunner::MatchRunner(const MatchConfig& config, std::uint64_t seed, MatchObserver* observer)
    : impl_(std::make_unique<Impl>(config, seed, observer)) {}

MatchRunner::~MatchRunner() = default;

void MatchRunner::SetExternal(TeamColor team) { impl_->external[static_cast<int>(team)] = true; }

bool MatchRunner::external(TeamColor team) const { return impl_->external[static_cast<int>(team)]; }

bool MatchRunner::done() const { return impl_->sim.state().tick >= impl_->end_tick; }

const WorldState& MatchRunner::world() const { return impl_->sim.state(); }

const MatchConfig& MatchRunner::config() const { return impl_->cfg; }

void MatchRunner::Sense() { impl_->Sense(); }

const Estimates& MatchRunner::estimates() const { return impl_->est; }

void MatchRunner::SetTeamCommands(TeamColor team,
                                  const std::array<WheelCommand, kRobotsPerTeam>& wheels) {
  const int t = static_cast<int>(team);
  if (!impl_->external[t]) throw std::logic_error("SetTeamCommands: team is not external");
  for (int id = 0; id < kRobotsPerTeam; ++id)
    impl_->external_cmds[t * kRobotsPerTeam + id] = wheels[id];
}

PeriodEvents MatchRunner::Advance() {
  if (!impl_->sensed) impl_->Sense();
  return impl_->Advance();
}

void MatchRunner::Place(const WorldState& placed) {
  WorldState s = placed;
  s.tick = impl_->sim.state().tick;
  s.score = impl_->sim.state().score;
  s.half = impl_->sim.state().half;
  impl_->sim.SetState(s);
  impl_->Restart(TickToSeconds(s.tick), false, false);
}

MatchResult MatchRunner::Finish() {
  Impl& m = *impl_;
  MatchResult& res = m.res;
  const WorldState& w = m.sim.state();
  res.home.goals = w.score.yellow;
  res.away.goals = w.score.blue;
  for (TeamResult* tr : {&res.home, &res.away}) {
    const TeamCounters& c = m.shots.team(tr->color);
    tr->shots = c.shots;
    tr->shots_on_target = c.shots_on_target;
    tr->time_to_first_shot_s = c.first_shot_s;
    tr->possession = m.shots.Possession(tr->color);
  }
  res.vision.ball_mm = Summarize(m.ball_err);
  res.vision.robot_mm = Summarize(m.robot_err);
  res.vision.heading_deg = Summarize(m.heading_err);
  if (m.processed > 0) {
    res.vision.ball_found_rate = static_cast<double>(m.ball_found) / m.processed;
    res.vision.window_hit_rate =
        m.vision_mode ? static_cast<double>(m.window_hits) / m.processed : 0.0;
  }
  if (m.robot_slots > 0) {
    res.vision.robot_found_rate = static_cast<double>(m.robots_found) / m.robot_slots;
  }
  res.warnings = PlausibilityWarnings(res);
  res.predictor_mm = Summarize(m.pred_err);
  if (m.cfg.collect_rule_stats) {
    for (int team = 0; team < 2; ++team) {
      const auto it = m.motions.find({team, ControllerKind::kFuzzy});
      if (it == m.motions.end()) continue;
      const auto* f = dynamic_cast<const controller::FuzzyController*>(it->second.get());
      if (f) res.rule_stats[team] = f->RuleShares();
    }
  }
  res.final_hash = Hash(w);
  res.timing.vision_ms_mean = m.processed > 0 && m.vision_mode ? m.vision_ms / m.processed : 0.0;
  res.timing.windowed_rate = m.processed > 0 ? static_cast<double>(m.windowed) / m.processed : 0.0;
  return res;
}

MatchResult RunMatch(const MatchConfig& cfg, std::uint64_t seed, MatchObserver* observer) {
  const auto wall0 = std::chrono::steady_clock::now();
  MatchRunner runner(cfg, seed, observer);
  while (!runner.done()) {
    runner.Sense();
    runner.Advance();
  }
  MatchResult res = runner.Finish();
  Timing& tm = res.timing;
  tm.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  tm.realtime_factor = tm.wall_s > 0 ? cfg.options.duration_s / tm.wall_s : 0.0;
  return res;
}

}  // namespace sb::match
