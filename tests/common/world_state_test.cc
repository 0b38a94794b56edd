#include "common/world_state.h"

#include <gtest/gtest.h>

namespace sb {
namespace {

TEST(WorldState, CopyComparesEqualAndHashesEqual) {
  WorldState a;
  a.tick = 42;
  a.ball.pos = {0.1, -0.2};
  a.robots[4].pose = {0.3, 0.2, 1.0};
  const WorldState b = a;
  EXPECT_EQ(a, b);
  EXPECT_EQ(Hash(a), Hash(b));
}

TEST(WorldState, AnyFieldChangesTheHash) {
  WorldState a;
  const std::uint64_t h0 = Hash(a);
  WorldState b = a;
  b.robots[5].wheel.right_mps = 1e-12;
  EXPECT_NE(Hash(b), h0);
  WorldState c = a;
  c.score.blue = 1;
  EXPECT_NE(Hash(c), h0);
  WorldState d = a;
  d.yellow_defends_left = false;
  EXPECT_NE(Hash(d), h0);
  EXPECT_NE(a, d);
}

TEST(RobotIndex, RoundTrips) {
  for (int i = 0; i < kNumRobots; ++i) EXPECT_EQ(RobotIndex(RobotAt(i)), i);
  EXPECT_EQ(RobotIndex({TeamColor::kBlue, 0}), 3);
}

TEST(AttackSign, FollowsSides) {
  WorldState s;
  EXPECT_EQ(AttackSign(s, TeamColor::kYellow), +1);
  EXPECT_EQ(AttackSign(s, TeamColor::kBlue), -1);
  s.yellow_defends_left = false;
  EXPECT_EQ(AttackSign(s, TeamColor::kYellow), -1);
  EXPECT_EQ(AttackSign(s, TeamColor::kBlue), +1);
}

}  // namespace
}  // namespace sb
