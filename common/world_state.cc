#include "common/world_state.h"

#include "common/hash.h"

namespace sb {

std::uint64_t Hash(const WorldState& s) {
  Fnv1a f;
  f.Add(static_cast<std::uint64_t>(s.tick));
  for (const RobotState& r : s.robots) {
    f.Add(r.pose.x);
    f.Add(r.pose.y);
    f.Add(r.pose.theta);
    f.Add(r.twist.vx);
    f.Add(r.twist.vy);
    f.Add(r.twist.omega);
    f.Add(r.wheel.left_mps);
    f.Add(r.wheel.right_mps);
    f.Add(static_cast<std::uint64_t>(r.active));
  }
  f.Add(s.ball.pos.x);
  f.Add(s.ball.pos.y);
  f.Add(s.ball.vel.x);
  f.Add(s.ball.vel.y);
  f.Add(static_cast<std::uint64_t>(s.score.yellow));
  f.Add(static_cast<std::uint64_t>(s.score.blue));
  f.Add(static_cast<std::uint64_t>(s.half));
  f.Add(static_cast<std::uint64_t>(s.yellow_defends_left));
  f.Add(static_cast<std::uint64_t>(s.first_kickoff));
  return f.value();
}

}  // namespace sb
