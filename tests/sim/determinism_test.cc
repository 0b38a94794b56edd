// Same seed and inputs => the same world, bit for bit, at every tick.

#include <gtest/gtest.h>

#include <cinttypes>
#include <cstdio>

#include "common/rng.h"
#include "sim/demo.h"
#include "sim/sim.h"

namespace sb::sim {
namespace {

// Random wheel commands, re-drawn every 50-300 ms per robot, from a seeded Rng.
class RandomCommands {
 public:
  explicit RandomCommands(std::uint64_t seed) : rng_(Derive(seed, 2)) {}
  const std::array<WheelCommand, kNumRobots>& Next() {
    for (int i = 0; i < kNumRobots; ++i) {
      if (--hold_[i] > 0) continue;
      hold_[i] = 50 + static_cast<int>(rng_() % 250);
      cmd_[i] = {Uniform(rng_, -1.3, 1.3), Uniform(rng_, -1.3, 1.3)};
    }
    return cmd_;
  }

 private:
  Rng rng_;
  std::array<int, kNumRobots> hold_{};
  std::array<WheelCommand, kNumRobots> cmd_{};
};

TEST(DeterminismTest, TwoWorldsSideBySideAreIdenticalEveryTick) {
  const SimConfig c;
  Sim a(c), b(c);
  DemoDriver da(c, 42, 0.4), db(c, 42, 0.4);
  for (int k = 0; k < 20000; ++k) {
    const StepEvents ea = a.Step(da.Commands(a.state()));
    const StepEvents eb = b.Step(db.Commands(b.state()));
    ASSERT_EQ(a.state(), b.state()) << "tick " << k;
    ASSERT_EQ(ea.goal_for, eb.goal_for);
    ASSERT_EQ(ea.free_ball, eb.free_ball);
  }
}

TEST(DeterminismTest, SetStateRestartsIdentically) {
  // Two fresh worlds given the same placed state evolve identically.
  const SimConfig c;
  Sim a(c), b(c);
  WorldState s = KickoffState(c, TeamColor::kBlue, false);
  s.ball = {{0.2, -0.1}, {-1.5, 0.7}};
  a.SetState(s);
  b.SetState(s);
  RandomCommands ca(9), cb(9);
  for (int k = 0; k < 5000; ++k) {
    a.Step(ca.Next());
    b.Step(cb.Next());
    ASSERT_EQ(Hash(a.state()), Hash(b.state())) << "tick " << k;
  }
}

// The pinned result of a chaotic 60 s run (random commands, random kicks,
// referee on).
// If the physics changes on purpose, regenerate with
//   ctest --test-dir build/<dir> -R DeterminismTest.ChaoticRunHashIsPinned --output-on-failure
// and copy the printed hash here (say why in the change).
// 2026-12: WorldState gained first_kickoff (hashed), so the hash changed; the
// trajectory did not.
constexpr std::uint64_t kChaoticRunHash = 0x982c3cc65d85b8f9ull;

TEST(DeterminismTest, ChaoticRunHashIsPinned) {
  const SimConfig c;
  Sim sim(c);
  RandomCommands cmds(2026);
  Rng kicks(Derive(2026, 3));
  int events = 0;
  for (int k = 0; k < 60000; ++k) {
    if (k % 1500 == 0) {  // a hard random kick every 1.5 s keeps the ball busy
      WorldState s = sim.state();
      s.ball.vel = {Uniform(kicks, -4.0, 4.0), Uniform(kicks, -2.0, 2.0)};
      sim.SetState(s);
    }
    const StepEvents ev = sim.Step(cmds.Next());
    events += ev.goal_for.has_value() + ev.free_ball + ev.kickoff;
  }
  const std::uint64_t h = Hash(sim.state());
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%016" PRIx64, h);
  EXPECT_EQ(h, kChaoticRunHash) << "chaotic run hash is " << buf << " (score "
                                << sim.state().score.yellow << "-" << sim.state().score.blue << ", "
                                << events << " referee events)";
}

}  // namespace
}  // namespace sb::sim
