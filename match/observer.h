#pragma once
// Hooks into the loop for logs, plots, videos and scenario checks. Only plain
// data crosses this boundary, so observers need no module headers.

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "common/types.h"
#include "common/world_state.h"

namespace sb::match {

/// Where the overlay's marks go in the camera image (vision mode, set with
/// FrameInfo::frame): the recorder draws them, so it can lay out their labels.
struct OverlayPixels {
  std::optional<cv::Point2d> ball_predicted;                   ///< predicted ball (now + latency)
  std::array<std::optional<cv::Point2d>, kNumRobots> targets;  ///< each active robot's target
  std::array<std::optional<cv::Point2d>, kNumRobots> robots;   ///< measured robot tops (labels)
  bool ball_full_frame = false;  ///< the ball was searched in the full frame (window missed)
};

/// What the loop knows at one control frame (after vision, prediction and control).
struct FrameInfo {
  std::int64_t tick = 0;              ///< capture tick
  double time_s = 0.0;                ///< capture time
  const WorldState* truth = nullptr;  ///< ground truth at the capture tick
  bool measured = false;              ///< a frame was processed (not dropped)
  bool burst_dropped = false;         ///< dropped by an injected burst (MatchOptions::faults)
  std::array<bool, kNumRobots> battery_out{};  ///< robots whose battery is out (faults)
  std::array<bool, kNumRobots> removed{};      ///< robots taken off the pitch (faults)
  std::array<bool, kNumRobots> slipping{};     ///< robots in a wheel-slip burst (faults)
  bool occluded = false;                       ///< the ball is under an injected occluder (faults)
  bool camera_step = false;    ///< a light step or camera bump took effect this frame (faults)
  int latency_spike_ms = 0;    ///< extra command latency of this frame (faults)
  bool ball_coasting = false;  ///< the ball predictor ran without a measurement this frame
  std::optional<Vec2> ball_measured;                             ///< vision / noisy-truth ball
  std::array<std::optional<Pose2>, kNumRobots> robots_measured;  ///< per RobotIndex
  BallState ball_estimate;                                       ///< predictor estimate at time_s
  Vec2 ball_predicted;                                           ///< predictor at time_s + latency
  std::vector<Vec2> ball_forecast;                  ///< forecast points from ball_predicted
  std::array<Pose2, kNumRobots> targets{};          ///< each robot's current target pose
  std::array<const char*, kNumRobots> phases{};     ///< skill phase names
  std::array<WheelCommand, kNumRobots> commands{};  ///< commands issued this frame
  const cv::Mat* frame = nullptr;                   ///< camera frame with overlay (vision
                                                    ///< mode, only when WantsFrames())
  const cv::Mat* raw_frame = nullptr;               ///< the same frame without overlay (as `frame`)
  OverlayPixels pixels;                             ///< marks to draw on `frame` (as `frame`)
};

/// Receives the loop's frames and events; every method is optional.
class MatchObserver {
 public:
  virtual ~MatchObserver() = default;
  /// True when the observer needs camera frames with the overlay drawn.
  virtual bool WantsFrames() const { return false; }
  /// True when it needs the frame captured at `time_s` (asked every frame when
  /// WantsFrames()); the loop renders only the vision's windows of the others.
  virtual bool WantsFrameAt(double /*time_s*/) const { return WantsFrames(); }
  /// Once per control frame.
  virtual void OnFrame(const FrameInfo& /*info*/) {}
  /// A goal was counted at `time_s` (ball position just before the restart).
  virtual void OnGoal(double /*time_s*/, TeamColor /*scorer*/, Vec2 /*ball*/) {}
  /// The referee restarted play (kickoff or free ball).
  virtual void OnRestart(double /*time_s*/, bool /*kickoff*/) {}
};

/// Forwards to several observers.
class ObserverList : public MatchObserver {
 public:
  /// Adds an observer (not owned; null ignored).
  void Add(MatchObserver* o) {
    if (o) list_.push_back(o);
  }
  /// Any wants frames.
  bool WantsFrames() const override {
    for (auto* o : list_) {
      if (o->WantsFrames()) return true;
    }
    return false;
  }
  /// Any wants this frame.
  bool WantsFrameAt(double t) const override {
    for (auto* o : list_) {
      if (o->WantsFrameAt(t)) return true;
    }
    return false;
  }
  /// Forwards.
  void OnFrame(const FrameInfo& info) override {
    for (auto* o : list_) o->OnFrame(info);
  }
  /// Forwards.
  void OnGoal(double t, TeamColor c, Vec2 b) override {
    for (auto* o : list_) o->OnGoal(t, c, b);
  }
  /// Forwards.
  void OnRestart(double t, bool k) override {
    for (auto* o : list_) o->OnRestart(t, k);
  }
  /// True when empty.
  bool empty() const { return list_.empty(); }

 private:
  std::vector<MatchObserver*> list_;
};

}  // namespace sb::match
