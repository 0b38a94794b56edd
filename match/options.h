#pragma once
// Match options as plain data: what a scenario or config file can set.
// BuildMatchConfig (match/match.h) turns them into the modules' configs.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/choice.h"
#include "common/pattern.h"
#include "common/types.h"
#include "common/world_state.h"
#include "controller/motion.h"
#include "sim/camera/config.h"
#include "vision/calibration.h"
#include "vision/predict/ball_filter.h"

namespace sb::match {

/// Where the brains' observations come from.
enum class Mode {
  kVision,  ///< rendered camera frames -> vision pipeline -> predictor
  kTruth,   ///< ground truth (optionally noised) -> predictor; no rendering
};

using controller::ControllerKind;
using predict::PredictorKind;
using vision::CalibModel;

/// The camera description of a `camera:` block or a `--camera` file (io/camera_io.h):
/// each key overrides the renderer default (unset = default). Keys as in
/// docs/notes/camera.md.
struct CameraOverrides {
  std::optional<double> noise_sigma;  ///< Gaussian pixel noise (renderer units)
  std::optional<double> vignetting;   ///< uneven lighting strength
  std::optional<double> flicker;      ///< per-frame brightness flicker
  std::optional<double> exposure_s;   ///< motion-blur exposure
  std::optional<double> drop_rate;    ///< probability a frame is dropped
  std::optional<double> tilt_deg;     ///< camera pitch about world x
  std::optional<double> k1;           ///< radial distortion k1
  // The rest of camera::CameraConfig (model, imperfections, palette); in the run
  // object only when set, so the records of other runs are as before.
  std::optional<int> width_px;              ///< image width
  std::optional<int> height_px;             ///< image height
  std::optional<Vec3> position;             ///< optical centre, metres
  std::optional<double> roll_deg;           ///< roll about the optical axis
  std::optional<double> yaw_deg;            ///< yaw about world z
  std::optional<double> fov_y_deg;          ///< vertical field of view
  std::optional<double> k2;                 ///< radial distortion k2
  std::optional<double> lighting_gradient;  ///< left-right lighting gradient
  std::optional<double> light_gain;         ///< overall light level
  std::optional<int> max_blur_samples;      ///< cap on motion-blur time samples
  std::vector<camera::ClassColor> palette;  ///< painted colours by name, in file order
  /// Every key of `over` that is set replaces this one's (palette: by name).
  void MergeFrom(const CameraOverrides& over);
};

/// Applies the overrides to a camera configuration (palette names other than the
/// scene's paint a colour class, added when new).
void ApplyCameraOverrides(const CameraOverrides& o, camera::CameraConfig* c);

/// Noise added to ground truth in truth mode (per frame, independent). The
/// defaults stand for a good vision system (~1 mm, 0.5 deg) and make matches
/// depend on the seed (the physics itself has no random element).
struct TruthNoise {
  double pos_sigma_m = 0.001;               ///< ball and robot position noise
  double heading_sigma_rad = 0.0087266463;  ///< robot heading noise (0.5 degrees)
  double drop_rate = 0.0;                   ///< probability a frame yields no measurement
};

/// The ball hidden from the camera (vision: a grey card drawn over it; truth: the ball
/// measurement withheld) for `frames` control frames from `at_s`.
struct Occlusion {
  double at_s = 0.0;  ///< first hidden frame at or after this match time
  int frames = 1;     ///< control frames it lasts
  /// World rectangle (x0, y0, x1, y1) held 2 ball radii above the floor, hiding the ball
  /// while all of it is under the card (its centre 1.25 radii inside); unset: a card that
  /// follows the ball and always hides it.
  std::optional<std::array<double, 4>> rect_m;
};

/// The camera knocked at `at_s`: its pose moves, the vision keeps the old calibration.
struct CameraBump {
  double at_s = 0.0;     ///< from this match time on
  double du_px = 0.0;    ///< picture shift right, pixels at the field plane (camera moves -x)
  double dv_px = 0.0;    ///< picture shift down, pixels at the field plane (camera moves +y)
  double rot_deg = 0.0;  ///< camera yaw about the vertical (the picture turns about the nadir)
};

/// A step in the light: the camera's light_gain is multiplied by `gain` from `at_s`.
struct LightStep {
  double at_s = 0.0;  ///< from this match time on
  double gain = 1.0;  ///< factor on imperfections.light_gain
};

/// Colours drifting with time (vision mode): from the match start the picture's hue turns
/// and its gain changes linearly.
struct ColorDrift {
  double hue_deg_per_min = 0.0;  ///< hue rotation rate (degrees of hue per minute)
  double gain_per_min = 0.0;     ///< gain change per minute (gain = 1 + rate t / 60, >= 0)
};

/// Faults injected into a match (issue 13). Seeded from the match seed on their own
/// streams, so a match without faults plays exactly as before.
struct Faults {
  double drop_burst_per_s = 0.0;  ///< bursts of dropped frames start at this rate (per second)
  int drop_burst_frames = 0;      ///< consecutive frames each burst drops (both modes)
  /// Battery out: from this match time on, the robot's wheels get no drive (commanded 0,
  /// so its motors brake; the body stays on the pitch). Indexed by RobotIndex.
  std::array<std::optional<double>, kNumRobots> battery_out_s{};
  /// Removal: at this match time the robot is taken off the pitch (inactive to the end).
  std::array<std::optional<double>, kNumRobots> remove_s{};
  std::vector<Occlusion> occlusions;  ///< the ball hidden for a while
  /// Wheel slip: bursts start at this rate per robot (per second) ...
  double slip_burst_per_s = 0.0;
  int slip_burst_frames = 0;   ///< ... last this many control frames ...
  double slip_fraction = 1.0;  ///< ... and the wheels deliver this share of the command
  /// Latency spikes: bursts start at this rate (per second) ...
  double latency_spike_per_s = 0.0;
  int latency_spike_frames = 0;           ///< ... last this many frames ...
  int latency_spike_ms = 0;               ///< ... and add this to the command latency
  std::optional<LightStep> light_step;    ///< a step in the lighting (vision mode)
  std::optional<CameraBump> camera_bump;  ///< the camera knocked (vision mode)
  std::optional<ColorDrift> color_drift;  ///< colours drifting (vision mode)
  /// True when any fault is configured.
  bool Any() const {
    for (int i = 0; i < kNumRobots; ++i) {
      if (battery_out_s[i] || remove_s[i]) return true;
    }
    return drop_burst_per_s > 0.0 || !occlusions.empty() || slip_burst_per_s > 0.0 ||
           latency_spike_per_s > 0.0 || light_step || camera_bump || color_drift;
  }
  /// True when a fault changes the camera's picture (vision mode).
  bool Camera() const { return light_step || camera_bump || color_drift || !occlusions.empty(); }
};

/// One robot's starting placement in a scenario.
struct RobotSetup {
  RobotId id;                                ///< which robot
  bool active = true;                        ///< on the pitch
  Pose2 pose;                                ///< start pose
  Twist twist;                               ///< start velocity
  std::optional<Pose2> goto_target;          ///< drive straight to this pose with the motion
                                             ///< controller instead of playing the strategy
  std::optional<ControllerKind> controller;  ///< motion controller override for this robot
};

/// How the world starts.
struct InitialState {
  TeamColor kicking_team = TeamColor::kYellow;  ///< who kicks off the first half
  bool explicit_robots = false;                 ///< true: robots not listed are inactive
  std::vector<RobotSetup> robots;               ///< placements (override the kickoff ones)
  std::optional<BallState> ball;                ///< ball placement (overrides the kickoff one)
};

/// One team's motion-controller settings beyond the controller's kind.
struct ControllerSettings {
  controller::MotionGains gains;              ///< the paper's by default
  std::optional<controller::RuleBase> rules;  ///< fuzzy rule base (unset = the shipped one)
  controller::Arrival arrival;  ///< where the team's robots stop and turn (the task's rule)
};

/// Everything a match needs that is not a module default.
struct MatchOptions {
  Mode mode = Mode::kVision;                                       ///< observation source
  double duration_s = 300.0;                                       ///< game length
  ControllerKind yellow_controller = ControllerKind::kFuzzy;       ///< yellow (home)
  ControllerKind blue_controller = ControllerKind::kProportional;  ///< blue (away)
  /// Ablation: the goalkeeper (id 0) of a team driven by this controller instead of the
  /// team's, while it keeps goal or clears (unset = the team's controller).
  std::optional<ControllerKind> yellow_keeper_controller;
  std::optional<ControllerKind> blue_keeper_controller;  ///< as yellow_keeper_controller
  /// Gains and rule base per team colour (yellow, blue): what `tune` changes.
  std::array<ControllerSettings, 2> settings;
  int period_ms = 35;                                ///< control / camera period T (ticks)
  int latency_ms = 35;                               ///< actuation latency (default one frame)
  PredictorKind predictor = PredictorKind::kKalman;  ///< ball filter
  CalibModel calib_model = CalibModel::kCamera;      ///< image -> world model
  CameraOverrides camera;                            ///< renderer overrides (vision mode)
  TruthNoise truth_noise;                            ///< truth-mode noise
  bool referee = true;                               ///< goals, kickoff, free ball
  bool two_halves = true;                            ///< halves of duration/2
  bool switch_sides_at_half = false;                 ///< teams swap goals at half time
  std::optional<double> stuck_s;    ///< free ball after the ball is stuck this long
  bool yellow_defends_left = true;  ///< yellow's goal is at x < 0
  int forecast_steps = 30;          ///< ball forecast points per observation
  InitialState initial;             ///< start placement
  Faults faults;                    ///< injected faults (none by default)
  /// Robot-top patterns of the yellow and blue team (vision mode: what the camera
  /// shows and the vision looks for); footprint and ball must match the physics.
  std::array<RobotPattern, 2> patterns{};
};

/// Throws std::invalid_argument naming the first bad field.
void Validate(const MatchOptions& o);

}  // namespace sb::match

/// Names of the observation sources ("vision", "truth").
template <>
struct sb::ChoiceTable<sb::match::Mode> {
  static constexpr std::array<std::pair<match::Mode, const char*>, 2> kNames{
      {{match::Mode::kVision, "vision"}, {match::Mode::kTruth, "truth"}}};
};
