#include "match/scenario.h"

#include "common/rng.h"

namespace sb::match {

void SetTestController(Scenario* s, ControllerKind controller) {
  (s->test_team == TeamColor::kYellow ? s->options.yellow_controller : s->options.blue_controller) =
      controller;
  for (auto& r : s->options.initial.robots) {
    if (r.id.team == s->test_team && r.controller) r.controller = controller;
  }
}

std::vector<std::string> CheckNames(const Expectations& e) {
  // The order of bench::Evaluate (tests/bench/scenario_check_test.cc holds them equal).
  std::vector<std::string> n;
  if (e.goal_within) n.push_back("goal_within_s");
  if (e.shot_within) n.push_back("shot_within_s");
  if (e.touch_within) n.push_back("touch_within_s");
  if (e.no_goal) n.push_back("no_goal");
  if (e.no_goal_against) n.push_back("no_goal_against");
  if (e.ball_error_mm_p95_below) n.push_back("ball_error_mm_p95_below");
  if (e.predictor_error_mm_p95_below) n.push_back("predictor_error_mm_p95_below");
  if (e.ball_found_rate_above) n.push_back("ball_found_rate_above");
  if (e.free_ball_within_s) n.push_back("free_ball_within_s");
  for (std::size_t i = 0; i < e.reach.size(); ++i) {
    n.push_back("robot_reaches_pose_within_s" +
                (e.reach.size() == 1 ? std::string() : "." + std::to_string(i + 1)));
  }
  if (e.robot_contact_within_s) n.push_back("robot_contact_within_s");
  if (e.robot_overlap_mm_below) n.push_back("robot_overlap_mm_below");
  if (e.reacquire_within_frames) n.push_back("reacquire_within_frames");
  if (e.coasting_frames_above) n.push_back("coasting_frames_above");
  if (e.coasting_error_mm_p95_below) n.push_back("coasting_error_mm_p95_below");
  if (e.coasts_while_occluded) n.push_back("coasts_while_occluded");
  if (e.removed_robots_gone) n.push_back("removed_robots_gone");
  if (e.battery_out_moves_below_m) n.push_back("battery_out_moves_below_m");
  if (e.robots_stay_inside) n.push_back(kInvariantCheck);
  return n;
}

std::uint64_t ScenarioSeed(std::uint64_t seed, int k) {
  return k == 0 ? seed : Derive(seed, kScenarioSeedStream + static_cast<std::uint64_t>(k));
}

}  // namespace sb::match
