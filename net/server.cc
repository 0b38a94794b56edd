#include "net/server.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <thread>
#include <vector>

#include "common/stats.h"
#include "match/runner.h"

namespace sb::net {
namespace {

using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// "30 s", "1.5 s".
std::string Seconds(int ms) {
  char b[32];
  std::snprintf(b, sizeof b, "%g s", 1e-3 * ms);
  return b;
}

void Add(TeamCounters* to, const TeamCounters& n) {
  to->packets += n.packets;
  to->commands += n.commands;
  to->dropped += n.dropped;
  to->ignored += n.ignored;
  to->saturated += n.saturated;
  to->late += n.late;
  to->replacements += n.replacements;
  to->placements += n.placements;
}

// One match over the network; the state of Serve between periods.
class Session {
 public:
  Session(const match::MatchConfig& cfg, std::uint64_t seed, const ServeOptions& opt,
          match::MatchObserver* observer, const ServeHooks& hooks)
      : opt_(opt),
        hooks_(hooks),
        runner_(cfg, seed, observer),
        field_(cfg.sim.field),
        max_wheel_(cfg.sim.robot.max_wheel_speed_mps),
        period_ms_(cfg.options.period_ms),
        vision_feed_(cfg.options.mode == match::Mode::kVision) {
    const Endpoints& e = opt.endpoints;
    e.Validate();
    const int off = e.port_offset;
    vision_tx_ = std::make_unique<UdpSender>(e.vision_addr, e.vision_port + off, e.interface_addr);
    referee_tx_ =
        std::make_unique<UdpSender>(e.referee_addr, e.referee_port + off, e.interface_addr);
    command_rx_ =
        std::make_unique<UdpReceiver>(e.command_addr, e.command_port + off, e.interface_addr);
    placement_rx_ =
        std::make_unique<UdpReceiver>(e.placement_addr, e.placement_port + off, e.interface_addr);
    for (int team = 0; team < 2; ++team) {
      if (opt.external[team]) runner_.SetExternal(static_cast<TeamColor>(team));
    }
  }

  ServeResult Run() {
    const auto wall0 = Clock::now();
    const WorldState& w = runner_.world();
    for (int team = 0; team < 2; ++team) {
      if (opt_.external[team]) Notice(WaitingLine(static_cast<TeamColor>(team), opt_.endpoints));
    }
    ServeResult out;
    if (opt_.kickoff_stoppage) {
      BeginStoppage(Foul::kKickoff, w.first_kickoff, 0);
    } else {
      SendReferee(Foul::kGameOn, std::nullopt, 0);
    }
    bool first = true, silence_told = false;
    std::int64_t next_progress_ms = 1000;
    Clock::time_point step_end = wall0;
    bool stepped = false;  // a physics period ended since the last frame
    while (!runner_.done() && !Stopped()) {
      // The truth is out as soon as the physics is done; the vision feed needs
      // the camera and the filters first. In a stoppage the world is frozen and
      // Sense measures only at its first frame: the feed repeats those estimates.
      if (vision_feed_) runner_.Sense();
      const std::string env = EncodeEnvironment(Feed(), field_);
      Send(*vision_tx_, env);
      ++stats_.frames_sent;
      if (stepped) latency_ms_.push_back(MsSince(step_end));
      if (!vision_feed_) runner_.Sense();
      Collect(env, first);
      first = false;
      if (Stopped()) break;  // before the period: the record ends at the last one played
      if (silent_) {
        out.end = ServeEnd::kNoTeam;
        out.silent = *silent_;
        break;
      }
      if (!opt_.sync && !silence_told && MsSince(wall0) >= opt_.wait_ms) {
        silence_told = true;
        for (int team = 0; team < 2; ++team) {
          if (opt_.external[team] && stats_.teams[team].packets == 0) {
            Notice(SilenceLine(static_cast<TeamColor>(team)) + "; playing on");
          }
        }
      }
      for (int team = 0; team < 2; ++team) {
        if (!opt_.external[team]) continue;
        std::array<WheelCommand, kRobotsPerTeam> mine{};
        for (int id = 0; id < kRobotsPerTeam; ++id) mine[id] = wheels_[team * kRobotsPerTeam + id];
        runner_.SetTeamCommands(static_cast<TeamColor>(team), mine);
      }
      if (stoppage_left_ms_ > 0) {
        stoppage_left_ms_ -= period_ms_;
        if (stoppage_left_ms_ <= 0) EndStoppage(clock_ms_ + period_ms_);  // play resumes next
        stepped = false;
      } else {
        const match::PeriodEvents ev = runner_.Advance();
        step_end = Clock::now();
        stepped = true;
        if (ev.kickoff) {
          const TeamColor kicker = ev.half_time  ? Opponent(w.first_kickoff)
                                   : ev.goal_for ? Opponent(*ev.goal_for)
                                                 : w.first_kickoff;
          BeginStoppage(Foul::kKickoff, kicker, 0);
        } else if (ev.free_ball) {
          BeginStoppage(Foul::kFreeBall, std::nullopt, QuadrantOf(w.ball.pos));
        }
      }
      clock_ms_ += period_ms_;
      if (opt_.speed > 0) {
        std::this_thread::sleep_until(
            wall0 + std::chrono::microseconds(static_cast<std::int64_t>(
                        std::llround(1e3 * static_cast<double>(clock_ms_) / opt_.speed))));
      }
      // Simulated time of play (frozen in stoppages): one call per second of the match.
      while (hooks_.progress && w.tick >= next_progress_ms) {
        ServeProgress p;
        p.time_s = TickToSeconds(w.tick);
        p.score = w.score;
        p.frames = stats_.frames_sent;
        p.packets = stats_.teams[0].packets + stats_.teams[1].packets;
        hooks_.progress(p);
        next_progress_ms += 1000;
      }
    }
    if (Stopped() && out.end == ServeEnd::kFull) out.end = ServeEnd::kInterrupted;
    SendReferee(Foul::kHalt, std::nullopt, 0);
    out.match = runner_.Finish();
    out.played_s = TickToSeconds(w.tick);
    const double wall_s = 1e-3 * MsSince(wall0);
    out.match.timing.wall_s = wall_s;
    out.match.timing.realtime_factor = wall_s > 0 ? out.played_s / wall_s : 0.0;
    if (!latency_ms_.empty()) {
      stats_.send_latency_ms_p50 = Quantile(latency_ms_, 0.50);
      stats_.send_latency_ms_p99 = Quantile(latency_ms_, 0.99);
    }
    out.stats = stats_;
    return out;
  }

 private:
  bool Stopped() const { return hooks_.stop && hooks_.stop->load(); }

  void Notice(const std::string& line) const {
    if (hooks_.notice) hooks_.notice(line);
  }

  std::string SilenceLine(TeamColor team) const {
    const Endpoints& e = opt_.endpoints;
    return std::string("no ") + TeamName(team) + " commands on " + e.command_addr + ":" +
           std::to_string(e.command_port + e.port_offset) + " within " + Seconds(opt_.wait_ms);
  }

  // What the teams see: the truth, or the filtered estimates of the vision.
  FeedFrame Feed() const {
    const WorldState& w = runner_.world();
    FeedFrame f;
    f.step_ms = static_cast<std::uint32_t>(clock_ms_);
    f.score = w.score;
    if (vision_feed_) {
      const match::Estimates& e = runner_.estimates();
      f.ball = e.ball;
      for (int i = 0; i < kNumRobots; ++i) {
        if (w.robots[i].active) f.robots[i] = e.robots[i];
      }
    } else {
      f.ball = w.ball;
      for (int i = 0; i < kNumRobots; ++i) {
        if (w.robots[i].active) f.robots[i] = w.robots[i];
      }
    }
    return f;
  }

  void Send(UdpSender& tx, const std::string& bytes) {
    if (!tx.Send(bytes)) ++stats_.send_failures;
  }

  void SendReferee(Foul foul, std::optional<TeamColor> team, int quadrant,
                   std::optional<std::int64_t> at_ms = std::nullopt) {
    RefereeCommand c;
    c.foul = foul;
    c.team = team;
    c.quadrant = quadrant;
    c.timestamp_s = 1e-3 * static_cast<double>(at_ms.value_or(clock_ms_));
    c.half = runner_.world().half;
    Send(*referee_tx_, EncodeRefereeCommand(c));
    ++stats_.referee_commands;
  }

  void BeginStoppage(Foul foul, std::optional<TeamColor> team, int quadrant) {
    ++stats_.stoppages;
    SendReferee(foul, team, quadrant);
    placements_ = {};
    stoppage_left_ms_ = opt_.stoppage_ms;
    if (stoppage_left_ms_ <= 0) EndStoppage(clock_ms_);
  }

  // Teams' placements over the referee's automatic one, then play.
  void EndStoppage(std::int64_t resume_ms) {
    stoppage_left_ms_ = 0;
    for (int team = 0; team < 2; ++team) {
      if (!placements_[team]) continue;
      WorldState s = runner_.world();
      for (const RobotPlacement& r : placements_[team]->robots) PutAtRest(&s.robot(r.id), r.pose);
      if (TryPlace(s)) {
        stats_.teams[team].placements +=
            static_cast<std::int64_t>(placements_[team]->robots.size());
      } else {
        stats_.teams[team].dropped += static_cast<std::int64_t>(placements_[team]->robots.size());
      }
    }
    placements_ = {};
    SendReferee(Foul::kGameOn, std::nullopt, 0, resume_ms);
  }

  static void PutAtRest(RobotState* r, const Pose2& pose) {
    r->pose = pose;
    r->twist = {};
    r->wheel = {};
  }

  bool TryPlace(const WorldState& s) {
    try {
      runner_.Place(s);
      return true;
    } catch (const std::invalid_argument&) {
      return false;  // a body off the pitch after all: the world is unchanged
    }
  }

  void HandlePacket(const std::string& d) {
    const auto pkt = DecodePacket(d.data(), d.size(), max_wheel_, field_);
    if (!pkt) {
      ++stats_.malformed;
      return;
    }
    for (int team = 0; team < 2; ++team) {
      if (opt_.external[team]) Add(&stats_.teams[team], pkt->counters[team]);
    }
    for (int i = 0; i < kNumRobots; ++i) {
      // Commands for a built-in team are not the network's to give.
      if (!pkt->wheels[i] || !opt_.external[i / kRobotsPerTeam]) continue;
      wheels_[i] = *pkt->wheels[i];
      fresh_[i] = true;
    }
    if (pkt->ball || !pkt->robots.empty()) {
      WorldState s = runner_.world();
      if (pkt->ball) s.ball = *pkt->ball;
      for (const RobotPlacement& r : pkt->robots) {
        PutAtRest(&s.robot(r.id), r.pose);
        s.robot(r.id).active = r.active;  // FIRASim's turnon
      }
      if (!TryPlace(s)) {
        ++stats_.teams[0].dropped;
      } else if (pkt->ball) {
        ++stats_.ball_replacements;
      }
    }
  }

  void HandlePlacement(const std::string& d) {
    const auto p = DecodePlacement(d.data(), d.size(), field_);
    if (!p) {
      ++stats_.malformed;
      return;
    }
    const int team = static_cast<int>(p->team);
    if (!opt_.external[team]) return;
    stats_.teams[team].dropped += p->dropped;
    if (stoppage_left_ms_ > 0) {
      placements_[team] = *p;  // the last one before GAME_ON counts
    } else {
      stats_.teams[team].dropped += static_cast<std::int64_t>(p->robots.size());  // not now
    }
  }

  // An external team with an active robot not commanded since the last frame.
  bool Waiting(int team) const {
    if (!opt_.external[team]) return false;
    for (int id = 0; id < kRobotsPerTeam; ++id) {
      const int i = team * kRobotsPerTeam + id;
      if (runner_.world().robots[i].active && !fresh_[i]) return true;
    }
    return false;
  }

  bool AllFresh() const { return !Waiting(0) && !Waiting(1); }

  // The datagrams of this period: in lockstep, until every external robot is
  // commanded (frame 0 is resent until the teams are up); then whatever is queued.
  void Collect(const std::string& env, bool first) {
    fresh_ = {};
    const bool any_external = opt_.external[0] || opt_.external[1];
    if (opt_.sync && any_external) {
      const auto t0 = Clock::now();
      const double limit_ms = first ? opt_.wait_ms : opt_.sync_timeout_ms;
      auto last_send = t0;
      while (!AllFresh() && !Stopped()) {
        const double left_ms = limit_ms - MsSince(t0);
        if (left_ms <= 0) {
          for (int team = 0; team < 2; ++team) {
            if (Waiting(team)) ++stats_.teams[team].late;
            // Nothing at all from a team in the whole wait: nobody is there.
            if (first && opt_.external[team] && stats_.teams[team].packets == 0 && !silent_) {
              silent_ = static_cast<TeamColor>(team);
            }
          }
          break;
        }
        // Sliced, so a stop is seen within 50 ms.
        const double slice_ms = std::min(left_ms, 50.0);
        if (auto d = command_rx_->Receive(
                std::chrono::microseconds(static_cast<std::int64_t>(1e3 * slice_ms)))) {
          HandlePacket(*d);
        } else if (first && MsSince(last_send) >= 50.0) {
          Send(*vision_tx_, env);  // a team that joined late sees frame 0 too
          last_send = Clock::now();
        }
      }
    }
    // Bounded: a flood cannot stall the match (the kernel drops the rest).
    for (int n = 0; n < kMaxPerPeriod; ++n) {
      auto d = command_rx_->Poll();
      if (!d) break;
      HandlePacket(*d);
    }
    for (int n = 0; n < kMaxPerPeriod; ++n) {
      auto d = placement_rx_->Poll();
      if (!d) break;
      HandlePlacement(*d);
    }
  }

  static constexpr int kMaxPerPeriod = 256;

  ServeOptions opt_;
  ServeHooks hooks_;
  match::MatchRunner runner_;
  FieldGeometry field_;
  double max_wheel_;
  std::int64_t period_ms_;
  bool vision_feed_;
  std::unique_ptr<UdpSender> vision_tx_, referee_tx_;
  std::unique_ptr<UdpReceiver> command_rx_, placement_rx_;
  std::array<WheelCommand, kNumRobots> wheels_{};
  std::array<bool, kNumRobots> fresh_{};
  std::array<std::optional<Placement>, 2> placements_{};
  std::int64_t clock_ms_ = 0;
  std::int64_t stoppage_left_ms_ = 0;
  std::optional<TeamColor> silent_;  // lockstep: a team that sent nothing within wait_ms
  ServeStats stats_;
  std::vector<double> latency_ms_;
};

}  // namespace

std::string WaitingLine(TeamColor team, const Endpoints& e) {
  const int off = e.port_offset;
  return std::string("waiting for ") + TeamName(team) + " commands on " + e.command_addr + ":" +
         std::to_string(e.command_port + off) + " (port offset " + std::to_string(off) +
         "); vision on " + e.vision_addr + ":" + std::to_string(e.vision_port + off) +
         ", referee on " + e.referee_addr + ":" + std::to_string(e.referee_port + off);
}

ServeResult Serve(const match::MatchConfig& config, std::uint64_t seed, const ServeOptions& options,
                  match::MatchObserver* observer, const ServeHooks& hooks) {
  if (!(options.speed >= 0) || !std::isfinite(options.speed)) {
    throw std::invalid_argument("speed: must be a finite number >= 0 (0 = as fast as possible)");
  }
  if (options.sync_timeout_ms < 1 || options.wait_ms < 1 || options.stoppage_ms < 0) {
    throw std::invalid_argument("sync timeouts must be >= 1 ms and the stoppage >= 0 ms");
  }
  Session s(config, seed, options, observer, hooks);
  return s.Run();
}

}  // namespace sb::net
