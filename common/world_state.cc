#include "common/world_state.h"

#include <bit>
#include <cstring>

namespace sb {
namespace {

// FNV-1a over explicit fields, never raw struct bytes (padding is unspecified).
class Fnv {
 public:
  void Add(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      h_ ^= (v >> (8 * i)) & 0xffu;
      h_ *= 0x100000001b3ull;
    }
  }
  void Add(double d) { Add(std::bit_cast<std::uint64_t>(d)); }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

}  // namespace

std::uint64_t Hash(const WorldState& s) {
  Fnv f;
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
  return f.value();
}

}  // namespace sb
