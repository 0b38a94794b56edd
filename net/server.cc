#include "net/server.h"

#include <chrono>
#include <cmath>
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
          match::MatchObserver* observer)
      : opt_(opt),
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

  ServeResult Run(const std::function<void(double)>& progress) {
    const auto wall0 = Clock::now();
    const WorldState& w = runner_.world();
    if (opt_.kickoff_stoppage) {
      BeginStoppage(Foul::kKickoff, w.first_kickoff, 0);
    } else {
      SendReferee(Foul::kGameOn, std::nullopt, 0);
    }
    bool first = true;
    std::int64_t next_progress_ms = 1000;
    Clock::time_point step_end = wall0;
    bool stepped = false;  // a physics period ended since the last frame
    while (!runner_.done()) {
      // The truth is out as soon as the physics is done; the vision feed needs
      // the camera and the filters first.
      if (vision_feed_) runner_.Sense();
      const std::string env = EncodeEnvironment(Feed(), field_);
      Send(*vision_tx_, env);
      ++stats_.frames_sent;
      if (stepped) latency_ms_.push_back(MsSince(step_end));
      if (!vision_feed_) runner_.Sense();
      Collect(env, first);
      first = false;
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
      if (progress && clock_ms_ >= next_progress_ms) {
        progress(TickToSeconds(w.tick));
        next_progress_ms += 1000;
      }
    }
    SendReferee(Foul::kHalt, std::nullopt, 0);
    ServeResult out;
    out.match = runner_.Finish();
    const double wall_s = 1e-3 * MsSince(wall0);
    out.match.timing.wall_s = wall_s;
    out.match.timing.realtime_factor = wall_s > 0 ? out.match.duration_s / wall_s : 0.0;
    if (!latency_ms_.empty()) {
      stats_.send_latency_ms_p50 = Quantile(latency_ms_, 0.50);
      stats_.send_latency_ms_p99 = Quantile(latency_ms_, 0.99);
    }
    out.stats = stats_;
    return out;
  }

 private:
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
      const double limit_ms = first ? opt_.start_timeout_ms : opt_.sync_timeout_ms;
      auto last_send = t0;
      while (!AllFresh()) {
        const double left_ms = limit_ms - MsSince(t0);
        if (left_ms <= 0) {
          for (int team = 0; team < 2; ++team) {
            if (Waiting(team)) ++stats_.teams[team].late;
          }
          break;
        }
        const double slice_ms = first ? std::min(left_ms, 50.0) : left_ms;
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
  ServeStats stats_;
  std::vector<double> latency_ms_;
};

}  // namespace

ServeResult Serve(const match::MatchConfig& config, std::uint64_t seed, const ServeOptions& options,
                  match::MatchObserver* observer, const std::function<void(double)>& progress) {
  if (!(options.speed >= 0) || !std::isfinite(options.speed)) {
    throw std::invalid_argument("speed: must be a finite number >= 0 (0 = as fast as possible)");
  }
  if (options.sync_timeout_ms < 1 || options.start_timeout_ms < 1 || options.stoppage_ms < 0) {
    throw std::invalid_argument("sync timeouts must be >= 1 ms and the stoppage >= 0 ms");
  }
  Session s(config, seed, options, observer);
  return s.Run(progress);
}

}  // namespace sb::net
