// serve over real loopback sockets, with a scripted C++ client in a thread:
// wheel commands move a robot where it is sent, replacement places bodies, a
// scripted shot scores, lockstep with a deterministic client is repeatable, and a
// served match with stoppages is match's match. Each test plays on a port offset
// it holds a lock for (port_offset.h), so two suites at once do not cross-talk.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <optional>
#include <thread>
#include <vector>

#include "common/angle.h"
#include "match/match.h"
#include "net/codec.h"
#include "net/proto/packet.pb.h"
#include "net/server.h"
#include "net/udp.h"
#include "tests/net/port_offset.h"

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

void ExpectReached(bool sync) {
  const test::PortOffset port;
  const int offset = port.value();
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

TEST(ServeTest, WheelCommandsDriveARobotToAPoseInLockstep) { ExpectReached(true); }

TEST(ServeTest, WheelCommandsDriveARobotToAPosePacedWithoutLockstep) { ExpectReached(false); }

TEST(ServeTest, WithoutCommandsTheExternalRobotStaysPut) {
  // The control for the two tests above: the robot moves only because of them.
  const test::PortOffset port;
  ScriptedClient client(port.value(), {-0.40, 0.0});  // "go where you are"
  LastTruth truth;
  PlayWith(&client, LoneRobot(2.0), Options(port.value(), true), &truth);
  EXPECT_NEAR(truth.world.robots[0].pose.x, -0.40, 0.005);
  EXPECT_NEAR(truth.world.robots[0].pose.y, 0.0, 0.005);
}

TEST(ServeTest, ReplacementPlacesTheBallAndARobot) {
  const test::PortOffset port;
  ScriptedClient client(port.value(), {-0.40, 0.0});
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
  const ServeResult r = PlayWith(&client, LoneRobot(1.0), Options(port.value(), true), nullptr);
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
  const test::PortOffset port;
  ScriptedClient client(port.value(), {-0.40, 0.0});
  bool sent = false;
  client.on_frame = [&](const FeedFrame& f, UdpSender& tx) {
    if (!sent && f.step_ms >= 160) {
      // Yellow defends x < 0, so a ball into the +x goal is yellow's.
      tx.Send(EncodeReplacement(BallState{{0.55, 0.0}, {1.5, 0.0}}, {}));
      sent = true;
    }
  };
  cfg.sim.referee.enabled = true;  // goals are the referee's
  const ServeResult r = PlayWith(&client, cfg, Options(port.value(), true), nullptr);
  EXPECT_EQ(r.match.home.goals, 1);
  EXPECT_EQ(client.last.score.yellow, 1);
  EXPECT_EQ(client.last.score.blue, 0);
}

TEST(ServeTest, LockstepWithADeterministicClientRepeats) {
  std::uint64_t hash[2];
  const test::PortOffset port;
  for (int k = 0; k < 2; ++k) {
    ScriptedClient client(port.value(), {0.2, -0.3});
    const ServeResult r = PlayWith(&client, LoneRobot(2.0), Options(port.value(), true), nullptr);
    hash[k] = r.match.final_hash;
  }
  EXPECT_EQ(hash[0], hash[1]);
}

TEST(ServeTest, FloodsAndGarbageAreCountedNeverFatal) {
  const test::PortOffset port;
  ScriptedClient client(port.value(), {0.0, 0.0});
  int sent = 0;
  client.on_frame = [&](const FeedFrame&, UdpSender& tx) {
    if (sent++ > 20) return;
    for (int i = 0; i < 50; ++i) tx.Send(std::string("\xff\xfe garbage", 10));
    tx.Send(std::string(kMaxDatagramBytes + 100, '\x08'));
  };
  const ServeResult r = PlayWith(&client, LoneRobot(1.0), Options(port.value(), true), nullptr);
  EXPECT_GT(r.stats.malformed, 100);
  EXPECT_EQ(r.stats.teams[0].late, 0);
}

TEST(ServeTest, StoppagesFreezePlayTakePlacementsAndEndInGameOn) {
  const test::PortOffset port;
  const int off = port.value();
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

// --- A served match with stoppages is match's match ---

// The default match (fuzzy v proportional, referee on) at serve's pace: 16 ms frames.
match::MatchConfig Default(match::Mode mode, double duration_s) {
  match::MatchOptions o;
  o.duration_s = duration_s;
  o.mode = mode;
  o.period_ms = 16;
  return match::BuildMatchConfig(o);
}

// Yellow's commands frame by frame, as the loop issued them.
struct CommandLog : match::MatchObserver {
  void OnFrame(const match::FrameInfo& f) override {
    yellow.push_back({f.commands[0], f.commands[1], f.commands[2]});
  }
  std::vector<std::array<WheelCommand, kRobotsPerTeam>> yellow;
};

// Frames the server played (OnFrame runs once per Advance).
struct PlayedCount : match::MatchObserver {
  void OnFrame(const match::FrameInfo&) override { ++played; }
  std::atomic<int> played{0};
};

// FIRASim's rad/s that the server decodes closest to `mps`. The wire cannot carry
// every m/s: r * 0.02 steps by about an ulp of m/s as r steps by one of its own, so a
// few commands decode an ulp off (counted; the physics steps in float, Box2D's).
double NearestFira(double mps) {
  const double first = WheelToFira(mps);
  double best = first;
  for (const double dir : {HUGE_VAL, -HUGE_VAL}) {
    double r = first;
    for (int k = 0; k < 4; ++k) {
      r = std::nextafter(r, dir);
      if (std::fabs(WheelFromFira(r) - mps) < std::fabs(WheelFromFira(best) - mps)) best = r;
    }
  }
  return best;
}

// Plays yellow in lockstep with the commands the built-in yellow team issued in a
// match: each frame is answered with the commands of the next frame to be played.
struct ReplayClient {
  ReplayClient(int offset, const CommandLog& log_, const PlayedCount& count_)
      : log(log_), count(count_) {
    Endpoints e;
    vision = std::make_unique<UdpReceiver>(e.vision_addr, e.vision_port + offset, e.interface_addr);
    command =
        std::make_unique<UdpSender>(e.command_addr, e.command_port + offset, e.interface_addr);
  }
  void Run() {
    std::optional<std::uint32_t> last;
    while (!stop) {
      const auto d = vision->Receive(std::chrono::microseconds(20000));
      if (!d) continue;
      const auto f = DecodeEnvironment(d->data(), d->size());
      if (!f || f->step_ms == last) continue;  // a resent frame 0 is answered once
      last = f->step_ms;
      // The server plays a frame only after this answer, and has shown OnFrame every
      // frame played before it: a stoppage frame gets the commands of the next one.
      const std::size_t k = std::min<std::size_t>(count.played, log.yellow.size() - 1);
      fira_message::sim_to_ref::Packet pkt;
      for (int id = 0; id < kRobotsPerTeam; ++id) {
        const WheelCommand& w = log.yellow[k][id];
        auto* c = pkt.mutable_cmd()->add_robot_commands();
        c->set_id(static_cast<std::uint32_t>(id));
        c->set_yellowteam(true);
        c->set_wheel_left(NearestFira(w.left_mps));
        c->set_wheel_right(NearestFira(w.right_mps));
        for (const auto& [sent, want] :
             {std::pair{c->wheel_left(), w.left_mps}, std::pair{c->wheel_right(), w.right_mps}}) {
          const double got = WheelFromFira(sent);
          if (got == want) continue;
          ++inexact;
          if (got != std::nextafter(want, got)) ++far;  // more than an ulp off
        }
      }
      command->Send(pkt.SerializeAsString());
    }
  }
  const CommandLog& log;
  const PlayedCount& count;
  std::unique_ptr<UdpReceiver> vision;
  std::unique_ptr<UdpSender> command;
  std::atomic<bool> stop{false};
  std::atomic<int> inexact{0}, far{0};
};

// What a double measurement changes: the samples and the match they steer.
void ExpectSameMatch(const match::MatchResult& served, const match::MatchResult& played) {
  EXPECT_EQ(served.frames, played.frames);
  EXPECT_EQ(served.vision.ball_mm.n, played.vision.ball_mm.n);
  EXPECT_EQ(served.vision.robot_mm.n, played.vision.robot_mm.n);
  EXPECT_EQ(served.vision.frames_dropped, played.vision.frames_dropped);
  EXPECT_EQ(served.predictor_mm.n, played.predictor_mm.n);
  EXPECT_EQ(served.coasting_frames, played.coasting_frames);
  EXPECT_EQ(served.vision.ball_mm.rmse, played.vision.ball_mm.rmse);
  EXPECT_EQ(served.vision.robot_mm.rmse, played.vision.robot_mm.rmse);
  EXPECT_EQ(served.vision.heading_deg.rmse, played.vision.heading_deg.rmse);
  EXPECT_EQ(served.predictor_mm.rmse, played.predictor_mm.rmse);
  EXPECT_EQ(served.predictor_mm.max, played.predictor_mm.max);
  EXPECT_EQ(served.home.goals, played.home.goals);
  EXPECT_EQ(served.away.goals, played.away.goals);
  EXPECT_EQ(served.home.shots, played.home.shots);
  EXPECT_EQ(served.away.shots, played.away.shots);
  EXPECT_EQ(served.home.possession, played.home.possession);
  EXPECT_EQ(served.kickoffs, played.kickoffs);
  EXPECT_EQ(served.free_balls, played.free_balls);
  EXPECT_EQ(served.final_hash, played.final_hash);
}

// One measurement per played frame, whatever the stoppages: in truth mode every frame
// not dropped yields the ball and each active robot (no occlusion here).
void ExpectOneSamplePerFrame(const match::MatchResult& r) {
  EXPECT_EQ(r.vision.ball_mm.n + r.vision.frames_dropped, r.frames);
  EXPECT_LE(r.predictor_mm.n, r.frames);
  EXPECT_LE(r.vision.robot_mm.n, r.frames * kNumRobots);
}

// Truth mode with a fifth of the frames dropped, so the drop draws are counted too.
match::MatchConfig Noisy(double duration_s) {
  match::MatchConfig cfg = Default(match::Mode::kTruth, duration_s);
  cfg.options.truth_noise.drop_rate = 0.2;
  return cfg;
}

// In a stoppage the world is frozen and serve keeps sending frames: sensing each of
// them would fuse one instant ~30 times at dt = 0 and count its samples again.
TEST(ServeTest, AServedMatchWithStoppagesSensesOncePerFrameAndIsMatchsMatch) {
  const match::MatchConfig cfg = Noisy(30.0);
  const std::uint64_t seed = 4;
  CommandLog log;
  const match::MatchResult played = match::RunMatch(cfg, seed, &log);
  ExpectOneSamplePerFrame(played);
  ASSERT_GT(played.kickoffs + played.free_balls, 0) << "no stoppage but the first: another seed";

  const test::PortOffset port;
  ServeOptions so = Options(port.value(), true);
  so.stoppage_ms = 480;  // 30 frames
  so.kickoff_stoppage = true;
  PlayedCount count;
  ReplayClient client(port.value(), log, count);
  std::thread t([&client] { client.Run(); });
  ServeResult r;
  try {
    r = Serve(cfg, seed, so, &count);
  } catch (...) {
    client.stop = true;
    t.join();
    throw;
  }
  client.stop = true;
  t.join();
  // Every command decoded to the built-in one, give or take an ulp for a few.
  EXPECT_EQ(client.far, 0);
  EXPECT_LT(client.inexact, played.frames / 20) << "commands an ulp off";
  EXPECT_EQ(r.stats.teams[0].late, 0);
  EXPECT_EQ(r.stats.stoppages, 1 + played.kickoffs + played.free_balls);
  // Frames sent: one a period played, and 30 a stoppage.
  EXPECT_EQ(r.stats.frames_sent, played.frames + 30 * r.stats.stoppages);
  ExpectOneSamplePerFrame(r.match);
  ExpectSameMatch(r.match, played);
}

// Both teams built in: serve with its stoppages plays match's match, in either feed.
TEST(ServeTest, ServeWithoutExternalSidesPlaysMatchsMatch) {
  std::vector<match::MatchConfig> cfgs = {Noisy(20.0)};
#if SB_WITH_OSMESA
  cfgs.push_back(Default(match::Mode::kVision, 5.0));  // the opening stoppage only
#endif
  for (const match::MatchConfig& cfg : cfgs) {
    const bool vision = cfg.options.mode == match::Mode::kVision;
    SCOPED_TRACE(vision ? "vision" : "truth");
    const match::MatchResult played = match::RunMatch(cfg, 2, nullptr);
    const test::PortOffset port;
    ServeOptions so = Options(port.value(), false);
    so.external = {false, false};
    so.speed = 0.0;
    so.stoppage_ms = 480;
    so.kickoff_stoppage = true;
    const ServeResult r = Serve(cfg, 2, so);
    EXPECT_GE(r.stats.stoppages, 1);
    if (!vision) ExpectOneSamplePerFrame(r.match);
    ExpectSameMatch(r.match, played);
  }
}

TEST(ServeTest, BadOptionsAreRefusedByName) {
  const test::PortOffset port;
  ServeOptions so = Options(port.value(), false);
  so.speed = -1;
  EXPECT_THROW(Serve(LoneRobot(1.0), 1, so), std::invalid_argument);
  so = Options(port.value(), false);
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
