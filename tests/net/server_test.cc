// serve over real loopback sockets, with a scripted C++ client in a thread:
// wheel commands move a robot where it is sent, replacement places bodies, a
// scripted shot scores, and lockstep with a deterministic client is repeatable.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>

#include "common/angle.h"
#include "match/match.h"
#include "net/codec.h"
#include "net/server.h"
#include "net/udp.h"

namespace sb::net {
namespace {

using std::chrono::milliseconds;

// Yellow 0 alone on the pitch, ball parked in a corner, referee off: nothing but
// our commands moves the robot.
match::MatchConfig LoneRobot(double duration_s) {
  match::MatchOptions o;
  o.duration_s = duration_s;
  o.mode = match::Mode::kTruth;  // the truth feed (vision feed: serve_client_test.sh)
  o.period_ms = 16;
  o.latency_ms = 0;
  o.referee = false;
  o.initial.explicit_robots = true;
  match::RobotSetup s;
  s.id = {TeamColor::kYellow, 0};
  s.pose = {-0.40, 0.0, 0.0};
  o.initial.robots.push_back(s);
  o.initial.ball = BallState{{0.60, -0.50}, {}};
  return match::BuildMatchConfig(o);
}

// Lockstep runs as fast as the client answers; without it the server is paced (10x
// real time), since unpaced and unsynchronised it would outrun any client.
ServeOptions Options(int offset, bool sync) {
  ServeOptions so;
  so.external = {true, false};
  so.speed = sync ? 0.0 : 10.0;
  so.sync = sync;
  so.sync_timeout_ms = 2000;
  so.stoppage_ms = 0;
  so.kickoff_stoppage = false;
  so.endpoints.port_offset = offset;
  return so;
}

// Records the last truth the loop saw.
class LastTruth : public match::MatchObserver {
 public:
  void OnFrame(const match::FrameInfo& info) override { world = *info.truth; }
  WorldState world;
};

// A unicycle go-to-point law in FIRASim units, as a team's own software would send.
std::array<WheelCommand, kRobotsPerTeam> GoTo(const RobotState& r, Vec2 target) {
  const double dx = target.x - r.pose.x, dy = target.y - r.pose.y;
  const double dist = std::hypot(dx, dy);
  const double err = WrapAngle(std::atan2(dy, dx) - r.pose.theta);
  const double v = dist < 0.01 ? 0.0 : std::min(0.4, 2.0 * dist) * std::cos(err);
  const double w = dist < 0.01 ? 0.0 : 4.0 * err;
  const double half = 0.5 * 0.065;
  return {WheelCommand{v - w * half, v + w * half}, {}, {}};
}

// Plays the yellow side: answers every frame with GoTo(target) until the server stops.
struct ScriptedClient {
  explicit ScriptedClient(int offset, Vec2 target_) : target(target_) {
    Endpoints e;
    e.port_offset = offset;
    vision = std::make_unique<UdpReceiver>(e.vision_addr, e.vision_port + offset, e.interface_addr);
    command =
        std::make_unique<UdpSender>(e.command_addr, e.command_port + offset, e.interface_addr);
  }
  void Run() {
    while (!stop) {
      const auto d = vision->Receive(std::chrono::microseconds(20000));
      if (!d) continue;
      const auto f = DecodeEnvironment(d->data(), d->size());
      if (!f) continue;
      ++frames;
      last = *f;
      const auto& me = f->robots[RobotIndex({TeamColor::kYellow, 0})];
      if (!me) continue;
      command->Send(EncodeCommands(TeamColor::kYellow, GoTo(*me, target)));
      if (on_frame) on_frame(*f, *command);
    }
  }
  Vec2 target;
  std::unique_ptr<UdpReceiver> vision;
  std::unique_ptr<UdpSender> command;
  std::atomic<bool> stop{false};
  int frames = 0;
  FeedFrame last;
  std::function<void(const FeedFrame&, UdpSender&)> on_frame;
};

ServeResult PlayWith(ScriptedClient* client, const match::MatchConfig& cfg, const ServeOptions& so,
                     match::MatchObserver* obs) {
  std::thread t([client] { client->Run(); });
  ServeResult r;
  try {
    r = Serve(cfg, 1, so, obs);
  } catch (...) {
    client->stop = true;
    t.join();
    throw;
  }
  client->stop = true;
  t.join();
  return r;
}

void ExpectReached(bool sync, int offset) {
  const Vec2 target{0.30, 0.25};
  ScriptedClient client(offset, target);
  LastTruth truth;
  const ServeResult r = PlayWith(&client, LoneRobot(6.0), Options(offset, sync), &truth);
  const Pose2 p = truth.world.robots[0].pose;
  EXPECT_LT(std::hypot(p.x - target.x, p.y - target.y), 0.03) << p.x << ", " << p.y;
  EXPECT_GT(r.stats.teams[0].commands, 0);
  EXPECT_EQ(r.stats.malformed, 0);
  if (sync) {
    EXPECT_EQ(r.stats.teams[0].late, 0);
  }
  EXPECT_GT(client.frames, 300);  // 6 s at 16 ms
}

TEST(ServeTest, WheelCommandsDriveARobotToAPoseInLockstep) { ExpectReached(true, 101); }

TEST(ServeTest, WheelCommandsDriveARobotToAPosePacedWithoutLockstep) { ExpectReached(false, 111); }

TEST(ServeTest, WithoutCommandsTheExternalRobotStaysPut) {
  // The control for the two tests above: the robot moves only because of them.
  ScriptedClient client(121, {-0.40, 0.0});  // "go where you are"
  LastTruth truth;
  PlayWith(&client, LoneRobot(2.0), Options(121, true), &truth);
  EXPECT_NEAR(truth.world.robots[0].pose.x, -0.40, 0.005);
  EXPECT_NEAR(truth.world.robots[0].pose.y, 0.0, 0.005);
}

TEST(ServeTest, ReplacementPlacesTheBallAndARobot) {
  ScriptedClient client(131, {-0.40, 0.0});
  bool sent = false;
  std::optional<FeedFrame> after;
  client.on_frame = [&](const FeedFrame& f, UdpSender& tx) {
    if (!sent && f.step_ms >= 160) {
      tx.Send(EncodeReplacement(BallState{{0.20, -0.30}, {}},
                                {{{TeamColor::kYellow, 1}, {-0.1, 0.3, kPi / 2}, true}}));
      sent = true;
    } else if (sent && !after && f.step_ms >= 480) {
      after = f;
    }
  };
  const ServeResult r = PlayWith(&client, LoneRobot(1.0), Options(131, true), nullptr);
  ASSERT_TRUE(after);
  ASSERT_TRUE(after->ball);
  // Where it was put, give or take what 0.3 s of physics does to a resting body.
  EXPECT_NEAR(after->ball->pos.x, 0.20, 2e-3);
  EXPECT_NEAR(after->ball->pos.y, -0.30, 2e-3);
  const auto& r1 = after->robots[RobotIndex({TeamColor::kYellow, 1})];
  ASSERT_TRUE(r1);  // was off the pitch: turnon brought it in
  EXPECT_NEAR(r1->pose.x, -0.1, 1e-3);
  EXPECT_NEAR(r1->pose.theta, kPi / 2, DegToRad(0.5));
  EXPECT_EQ(r.stats.teams[0].replacements, 1);
}

TEST(ServeTest, AScriptedShotScoresAndTheGoalCountsInTheFrames) {
  match::MatchConfig cfg = LoneRobot(3.0);
  ScriptedClient client(141, {-0.40, 0.0});
  bool sent = false;
  client.on_frame = [&](const FeedFrame& f, UdpSender& tx) {
    if (!sent && f.step_ms >= 160) {
      // Yellow defends x < 0, so a ball into the +x goal is yellow's.
      tx.Send(EncodeReplacement(BallState{{0.55, 0.0}, {1.5, 0.0}}, {}));
      sent = true;
    }
  };
  cfg.sim.referee.enabled = true;  // goals are the referee's
  const ServeResult r = PlayWith(&client, cfg, Options(141, true), nullptr);
  EXPECT_EQ(r.match.home.goals, 1);
  EXPECT_EQ(client.last.score.yellow, 1);
  EXPECT_EQ(client.last.score.blue, 0);
}

TEST(ServeTest, LockstepWithADeterministicClientRepeats) {
  std::uint64_t hash[2];
  for (int k = 0; k < 2; ++k) {
    ScriptedClient client(151, {0.2, -0.3});
    const ServeResult r = PlayWith(&client, LoneRobot(2.0), Options(151, true), nullptr);
    hash[k] = r.match.final_hash;
  }
  EXPECT_EQ(hash[0], hash[1]);
}

TEST(ServeTest, FloodsAndGarbageAreCountedNeverFatal) {
  ScriptedClient client(161, {0.0, 0.0});
  int sent = 0;
  client.on_frame = [&](const FeedFrame&, UdpSender& tx) {
    if (sent++ > 20) return;
    for (int i = 0; i < 50; ++i) tx.Send(std::string("\xff\xfe garbage", 10));
    tx.Send(std::string(kMaxDatagramBytes + 100, '\x08'));
  };
  const ServeResult r = PlayWith(&client, LoneRobot(1.0), Options(161, true), nullptr);
  EXPECT_GT(r.stats.malformed, 100);
  EXPECT_EQ(r.stats.teams[0].late, 0);
}

TEST(ServeTest, StoppagesFreezePlayTakePlacementsAndEndInGameOn) {
  const int off = 181;
  ServeOptions so = Options(off, true);
  so.stoppage_ms = 480;  // 30 frames of 16 ms
  so.kickoff_stoppage = true;
  Endpoints e;
  UdpReceiver referee(e.referee_addr, e.referee_port + off, e.interface_addr);
  UdpSender placement(e.placement_addr, e.placement_port + off, e.interface_addr);
  ScriptedClient client(off, {0.3, 0.3});  // drives hard all the time, stoppage or not
  std::optional<Pose2> during, after;
  client.on_frame = [&](const FeedFrame& f, UdpSender&) {
    const auto& me = f.robots[0];
    if (f.step_ms == 160) {
      Placement p;
      p.team = TeamColor::kYellow;
      p.robots = {{{TeamColor::kYellow, 0}, {-0.5, 0.3, DegToRad(45.0)}, true}};
      placement.Send(EncodePlacement(p));
    }
    if (f.step_ms == 320 && me) during = me->pose;
    if (f.step_ms == 496 && me) after = me->pose;  // the first frame after GAME_ON
  };
  const ServeResult r = PlayWith(&client, LoneRobot(1.0), so, nullptr);
  // Frozen: 320 ms of full-speed commands did not move the robot from its start.
  ASSERT_TRUE(during);
  EXPECT_NEAR(during->x, -0.40, 1e-9);
  EXPECT_NEAR(during->y, 0.0, 1e-9);
  // Then the team's placement, not the automatic one.
  ASSERT_TRUE(after);
  EXPECT_NEAR(after->x, -0.5, 0.01);
  EXPECT_NEAR(after->y, 0.3, 0.01);
  EXPECT_NEAR(after->theta, DegToRad(45.0), DegToRad(2.0));
  EXPECT_EQ(r.stats.teams[0].placements, 1);
  EXPECT_EQ(r.stats.stoppages, 1);
  // KICKOFF for the team that kicks off, GAME_ON, HALT.
  std::vector<RefereeCommand> seen;
  while (auto d = referee.Poll()) {
    if (auto c = DecodeRefereeCommand(d->data(), d->size())) seen.push_back(*c);
  }
  ASSERT_EQ(seen.size(), 3u);
  EXPECT_EQ(seen[0].foul, Foul::kKickoff);
  EXPECT_EQ(seen[0].team, TeamColor::kYellow);
  EXPECT_EQ(seen[0].half, 1);
  EXPECT_EQ(seen[1].foul, Foul::kGameOn);
  EXPECT_NEAR(seen[1].timestamp_s, 0.48, 1e-9);
  EXPECT_EQ(seen[2].foul, Foul::kHalt);
}

TEST(ServeTest, BadOptionsAreRefusedByName) {
  ServeOptions so = Options(171, false);
  so.speed = -1;
  EXPECT_THROW(Serve(LoneRobot(1.0), 1, so), std::invalid_argument);
  so = Options(171, false);
  so.endpoints.vision_addr = "not-an-address";
  try {
    Serve(LoneRobot(1.0), 1, so);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("vision address"), std::string::npos) << e.what();
  }
  so = Options(65535 - 10002 + 1, false);
  EXPECT_THROW(Serve(LoneRobot(1.0), 1, so), std::invalid_argument);
}

}  // namespace
}  // namespace sb::net
