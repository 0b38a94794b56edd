#pragma once
// --check-invariants: a match observer that checks, at every control frame, what
// must hold whatever the controllers do. A violation is a bug in the bench (physics,
// vision, controller), never a result.

#include <string>
#include <vector>

#include "match/observer.h"
#include "sim/sim.h"

namespace sb::bench {

/// Checks each frame: every number finite; ball and active robots inside the pitch
/// (sim::InsidePitch, `tol_m` of penetration allowed); no two bodies overlapping by
/// more than `tol_m`; wheel commands within the robot's limit; the score never
/// decreasing and rising only with a goal whose ball is past the goal line; vision
/// never placing two robot ids where one robot can be.
class InvariantChecker : public match::MatchObserver {
 public:
  /// `sim`: the pitch, robot and ball of the match checked.
  explicit InvariantChecker(const sim::SimConfig& sim, double tol_m = 0.005);
  /// Checks one frame.
  void OnFrame(const match::FrameInfo& info) override;
  /// Checks that the ball is past a goal line and counts the goal.
  void OnGoal(double time_s, TeamColor scorer, Vec2 ball) override;
  /// The violations found, "t=12.345 s: what" (at most kMaxKept kept; count() has all).
  const std::vector<std::string>& violations() const { return violations_; }
  /// How many violations, all kept or not.
  long count() const { return count_; }
  /// Frames checked.
  long frames() const { return frames_; }
  /// At most this many messages are kept.
  static constexpr std::size_t kMaxKept = 20;

 private:
  void Violation(double time_s, const std::string& what);

  sim::SimConfig sim_;
  double tol_m_;
  int last_goals_ = 0;  // score total at the last frame
  int goals_seen_ = 0;  // OnGoal calls so far
  long count_ = 0;
  long frames_ = 0;
  std::vector<std::string> violations_;
};

}  // namespace sb::bench
