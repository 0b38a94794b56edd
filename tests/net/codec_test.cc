// The protocol codecs against hand-built protobuf messages: units, the wheel
// mapping, degrees in replacements, and refusal of bad datagrams.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "common/angle.h"
#include "net/codec.h"
#include "net/proto/packet.pb.h"
#include "net/proto/vssref_command.pb.h"
#include "net/proto/vssref_placement.pb.h"

namespace sb::net {
namespace {

const FieldGeometry kField;
constexpr double kMax = 1.2;  // m/s, the default robot's wheel limit

std::string CommandPacket(std::initializer_list<std::tuple<int, bool, double, double>> cmds) {
  fira_message::sim_to_ref::Packet p;
  for (const auto& [id, yellow, l, r] : cmds) {
    auto* c = p.mutable_cmd()->add_robot_commands();
    c->set_id(static_cast<std::uint32_t>(id));
    c->set_yellowteam(yellow);
    c->set_wheel_left(l);
    c->set_wheel_right(r);
  }
  return p.SerializeAsString();
}

DecodedPacket Decode(const std::string& s) {
  auto d = DecodePacket(s.data(), s.size(), kMax, kField);
  EXPECT_TRUE(d.has_value());
  return d.value_or(DecodedPacket{});
}

TEST(CodecTest, WheelSpeedsAreRadPerSecondOfTheFiraSimWheel) {
  // 30 rad/s on a 0.02 m wheel is 0.6 m/s at the ground.
  const DecodedPacket d = Decode(CommandPacket({{1, false, 30.0, -10.0}}));
  const int i = RobotIndex({TeamColor::kBlue, 1});
  ASSERT_TRUE(d.wheels[i]);
  EXPECT_DOUBLE_EQ(d.wheels[i]->left_mps, 0.6);
  EXPECT_DOUBLE_EQ(d.wheels[i]->right_mps, -0.2);
  EXPECT_EQ(d.counters[1].commands, 1);
  EXPECT_EQ(d.counters[1].packets, 1);
  EXPECT_EQ(d.counters[0].packets, 0);
  for (int k = 0; k < kNumRobots; ++k) {
    if (k != i) {
      EXPECT_FALSE(d.wheels[k]) << k;
    }
  }
}

TEST(CodecTest, BadCommandsAreDroppedIgnoredOrSaturatedAndCounted) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const DecodedPacket d = Decode(CommandPacket({{0, true, nan, 1.0},
                                                {1, true, 1.0, inf},
                                                {3, true, 1.0, 1.0},
                                                {7, true, 1.0, 1.0},
                                                {2, true, 100.0, -1e9}}));
  const TeamCounters& n = d.counters[0];
  EXPECT_EQ(n.dropped, 2);
  EXPECT_EQ(n.ignored, 2);
  EXPECT_EQ(n.saturated, 1);
  EXPECT_EQ(n.commands, 1);
  EXPECT_FALSE(d.wheels[0]);
  EXPECT_FALSE(d.wheels[1]);
  ASSERT_TRUE(d.wheels[2]);
  EXPECT_DOUBLE_EQ(d.wheels[2]->left_mps, kMax);
  EXPECT_DOUBLE_EQ(d.wheels[2]->right_mps, -kMax);
}

TEST(CodecTest, OurCommandsRoundTripThroughFiraUnits) {
  const std::array<WheelCommand, kRobotsPerTeam> w{{{0.5, -0.25}, {0.0, 1.0}, {-1.2, 1.2}}};
  const std::string bytes = EncodeCommands(TeamColor::kBlue, w);
  fira_message::sim_to_ref::Packet p;
  ASSERT_TRUE(p.ParseFromString(bytes));
  ASSERT_EQ(p.cmd().robot_commands_size(), 3);
  EXPECT_FALSE(p.cmd().robot_commands(0).yellowteam());
  EXPECT_DOUBLE_EQ(p.cmd().robot_commands(0).wheel_left(), 25.0);  // 0.5 m/s / 0.02 m
  const DecodedPacket d = Decode(bytes);
  for (int id = 0; id < kRobotsPerTeam; ++id) {
    const auto& got = d.wheels[RobotIndex({TeamColor::kBlue, id})];
    ASSERT_TRUE(got);
    EXPECT_NEAR(got->left_mps, w[id].left_mps, 1e-12);
    EXPECT_NEAR(got->right_mps, w[id].right_mps, 1e-12);
  }
}

TEST(CodecTest, ReplacementOrientationIsInDegreesAndOffPitchBodiesAreDropped) {
  fira_message::sim_to_ref::Packet p;
  auto* rep = p.mutable_replace();
  rep->mutable_ball()->set_x(0.2);
  rep->mutable_ball()->set_y(-0.3);
  rep->mutable_ball()->set_vx(1.0);
  auto* r = rep->add_robots();
  r->set_yellowteam(true);
  r->set_turnon(true);
  r->mutable_position()->set_robot_id(1);
  r->mutable_position()->set_x(-0.1);
  r->mutable_position()->set_orientation(90.0);
  auto* off = rep->add_robots();
  off->set_yellowteam(false);
  off->mutable_position()->set_robot_id(0);
  off->mutable_position()->set_x(5.0);  // far outside the walls
  const DecodedPacket d = Decode(p.SerializeAsString());
  ASSERT_TRUE(d.ball);
  EXPECT_DOUBLE_EQ(d.ball->pos.x, 0.2);
  EXPECT_DOUBLE_EQ(d.ball->vel.x, 1.0);
  ASSERT_EQ(d.robots.size(), 1u);
  EXPECT_EQ(d.robots[0].id, (RobotId{TeamColor::kYellow, 1}));
  EXPECT_NEAR(d.robots[0].pose.theta, kPi / 2, 1e-12);
  EXPECT_TRUE(d.robots[0].active);
  EXPECT_EQ(d.counters[0].replacements, 1);
  EXPECT_EQ(d.counters[1].dropped, 1);
  // Our encoder writes degrees too.
  const DecodedPacket back = Decode(EncodeReplacement(std::nullopt, d.robots));
  ASSERT_EQ(back.robots.size(), 1u);
  EXPECT_NEAR(back.robots[0].pose.theta, kPi / 2, 1e-12);
}

TEST(CodecTest, GarbageTruncatedAndOversizedDatagramsAreRefused) {
  const std::string good = CommandPacket({{0, true, 1.0, 1.0}, {1, true, 2.0, 2.0}});
  EXPECT_TRUE(DecodePacket(good.data(), good.size(), kMax, kField));
  // Cut inside the second command's fields: not a valid message.
  const std::string cut = good.substr(0, good.size() - 3);
  EXPECT_FALSE(DecodePacket(cut.data(), cut.size(), kMax, kField));
  const std::string garbage = "\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff";
  EXPECT_FALSE(DecodePacket(garbage.data(), garbage.size(), kMax, kField));
  std::string big = good;
  while (big.size() <= kMaxDatagramBytes) big += good;  // still a valid message when parsed
  EXPECT_FALSE(DecodePacket(big.data(), big.size(), kMax, kField));
  EXPECT_FALSE(DecodeEnvironment(garbage.data(), garbage.size()));
  EXPECT_FALSE(DecodeRefereeCommand(garbage.data(), garbage.size()));
  EXPECT_FALSE(DecodePlacement(garbage.data(), garbage.size(), kField));
}

TEST(CodecTest, EnvironmentCarriesTheFrameFieldAndScore) {
  FeedFrame f;
  f.step_ms = 1234;
  f.ball = BallState{{0.1, -0.2}, {0.3, 0.4}};
  RobotState r;
  r.pose = {0.5, 0.25, 3 * kPi / 2};  // wrapped to (-pi, pi] on the wire
  r.twist = {0.1, 0.0, 2.0};
  f.robots[RobotIndex({TeamColor::kBlue, 2})] = r;
  f.score = {3, 1};
  const std::string bytes = EncodeEnvironment(f, kField);
  fira_message::sim_to_ref::Environment env;
  ASSERT_TRUE(env.ParseFromString(bytes));
  EXPECT_EQ(env.step(), 1234u);
  EXPECT_EQ(env.goals_yellow(), 3u);
  EXPECT_EQ(env.goals_blue(), 1u);
  EXPECT_DOUBLE_EQ(env.field().length(), 1.50);
  EXPECT_DOUBLE_EQ(env.field().width(), 1.30);
  EXPECT_DOUBLE_EQ(env.field().goal_width(), 0.40);
  EXPECT_EQ(env.frame().robots_yellow_size(), 0);
  ASSERT_EQ(env.frame().robots_blue_size(), 1);
  EXPECT_EQ(env.frame().robots_blue(0).robot_id(), 2u);
  EXPECT_NEAR(env.frame().robots_blue(0).orientation(), -kPi / 2, 1e-12);
  EXPECT_DOUBLE_EQ(env.frame().robots_blue(0).vorientation(), 2.0);
  const auto back = DecodeEnvironment(bytes.data(), bytes.size());
  ASSERT_TRUE(back);
  ASSERT_TRUE(back->ball);
  EXPECT_DOUBLE_EQ(back->ball->vel.y, 0.4);
  ASSERT_TRUE(back->robots[RobotIndex({TeamColor::kBlue, 2})]);
  EXPECT_FALSE(back->robots[0]);
  EXPECT_EQ(back->score, (Score{3, 1}));
}

TEST(CodecTest, QuadrantsStartTopRightAndGoAnticlockwise) {
  EXPECT_EQ(QuadrantOf({0.3, 0.4}), 1);
  EXPECT_EQ(QuadrantOf({-0.3, 0.4}), 2);
  EXPECT_EQ(QuadrantOf({-0.3, -0.4}), 3);
  EXPECT_EQ(QuadrantOf({0.3, -0.4}), 4);
}

TEST(CodecTest, RefereeCommandsUseVssRefWireValues) {
  RefereeCommand c;
  c.foul = Foul::kFreeBall;
  c.quadrant = 3;
  c.timestamp_s = 12.5;
  c.half = 2;
  const std::string bytes = EncodeRefereeCommand(c);
  VSSRef::ref_to_team::VSSRef_Command m;
  ASSERT_TRUE(m.ParseFromString(bytes));
  EXPECT_EQ(m.foul(), 3);
  EXPECT_EQ(m.teamcolor(), 2);  // NONE
  EXPECT_EQ(m.foulquadrant(), 3);
  EXPECT_EQ(m.gamehalf(), 2);
  c.foul = Foul::kKickoff;
  c.team = TeamColor::kYellow;
  const auto back =
      DecodeRefereeCommand(EncodeRefereeCommand(c).data(), EncodeRefereeCommand(c).size());
  ASSERT_TRUE(back);
  EXPECT_EQ(back->foul, Foul::kKickoff);
  EXPECT_EQ(back->team, TeamColor::kYellow);
}

TEST(CodecTest, PlacementsNeedAColourAndRefuseBadRobots) {
  Placement p;
  p.team = TeamColor::kBlue;
  p.robots = {{{TeamColor::kBlue, 0}, {0.3, 0.1, kPi}, true}};
  const std::string bytes = EncodePlacement(p);
  const auto back = DecodePlacement(bytes.data(), bytes.size(), kField);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->team, TeamColor::kBlue);
  ASSERT_EQ(back->robots.size(), 1u);
  EXPECT_NEAR(std::fabs(back->robots[0].pose.theta), kPi, 1e-12);

  VSSRef::team_to_ref::VSSRef_Placement m;
  m.mutable_world()->set_teamcolor(VSSRef::NONE);
  EXPECT_FALSE(DecodePlacement(m.SerializeAsString().data(), m.SerializeAsString().size(), kField));
  m.mutable_world()->set_teamcolor(VSSRef::YELLOW);
  auto* bad_id = m.mutable_world()->add_robots();
  bad_id->set_robot_id(4);
  auto* nan = m.mutable_world()->add_robots();
  nan->set_x(std::numeric_limits<double>::quiet_NaN());
  const std::string s = m.SerializeAsString();
  const auto refused = DecodePlacement(s.data(), s.size(), kField);
  ASSERT_TRUE(refused);
  EXPECT_TRUE(refused->robots.empty());
  EXPECT_EQ(refused->dropped, 2);
}

}  // namespace
}  // namespace sb::net
