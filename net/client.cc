#include "net/client.h"

#include <chrono>
#include <memory>
#include <stdexcept>
#include <vector>

#include "controller/motion.h"
#include "controller/strategy.h"
#include "net/codec.h"
#include "vision/predict/ball_filter.h"
#include "vision/predict/robot_filter.h"

namespace sb::net {

ClientStats RunClient(const match::MatchConfig& cfg, const ClientOptions& opt,
                      const std::function<void(const ClientStats&)>& progress) {
  const Endpoints& e = opt.endpoints;
  e.Validate();
  const int off = e.port_offset;
  UdpReceiver vision_rx(e.vision_addr, e.vision_port + off, e.interface_addr);
  UdpReceiver referee_rx(e.referee_addr, e.referee_port + off, e.interface_addr);
  UdpSender command_tx(e.command_addr, e.command_port + off, e.interface_addr);

  const int t = static_cast<int>(opt.team);
  const match::MatchOptions& o = cfg.options;
  const match::ControllerKind kind =
      opt.team == TeamColor::kYellow ? o.yellow_controller : o.blue_controller;
  const match::ControllerSettings& s = o.settings[t];
  const controller::TeamStrategy strategy(
      cfg.strategy, controller::MakeMotionController(
                        kind, cfg.limits, s.rules ? &*s.rules : nullptr, s.gains, s.arrival));
  controller::TeamState state{};
  auto predictor = predict::MakeBallPredictor(o.predictor, cfg.predictor);
  std::vector<predict::RobotFilter> filters(kNumRobots, predict::RobotFilter());
  auto restart = [&] {
    predictor->Reset();
    for (auto& f : filters) f.Reset();
  };

  ClientStats stats;
  int half = 1;
  auto drain_referee = [&] {
    while (auto d = referee_rx.Poll()) {
      const auto cmd = DecodeRefereeCommand(d->data(), d->size());
      if (!cmd) {
        ++stats.malformed;
        continue;
      }
      ++stats.referee_commands;
      if (cmd->half > 0) half = cmd->half;
      if (cmd->foul == Foul::kHalt) stats.halted = !opt.keep_going;
      if (cmd->foul == Foul::kKickoff || cmd->foul == Foul::kFreeBall) restart();
    }
  };
  bool have_frame = false;
  const double lead_s = 1e-3 * opt.lead_ms;
  using Clock = std::chrono::steady_clock;
  auto last_frame_wall = Clock::now();
  while (true) {
    drain_referee();
    if (stats.halted) break;
    const int wait_ms = have_frame ? opt.idle_timeout_ms : opt.start_timeout_ms;
    const auto left = std::chrono::milliseconds(wait_ms) - (Clock::now() - last_frame_wall);
    if (left <= std::chrono::milliseconds(0)) {
      if (!have_frame) {
        throw std::runtime_error("client: no Environment on " + e.vision_addr + ":" +
                                 std::to_string(e.vision_port + off) + " within " +
                                 std::to_string(opt.start_timeout_ms) + " ms");
      }
      break;
    }
    const auto d = vision_rx.Receive(std::min<std::chrono::microseconds>(
        std::chrono::duration_cast<std::chrono::microseconds>(left),
        std::chrono::microseconds(20000)));
    if (!d) continue;
    const auto frame = DecodeEnvironment(d->data(), d->size());
    if (!frame) {
      ++stats.malformed;
      continue;
    }
    last_frame_wall = Clock::now();
    // A frame sent again (a lockstep server waiting for a team to come up) is not
    // answered twice: a second answer would count for the server's next frame.
    if (have_frame && frame->step_ms == stats.last_step_ms) {
      ++stats.repeated;
      continue;
    }
    // The referee's commands sent before this frame are queued by now (loopback
    // delivers in send order per socket, and the server sends them first).
    drain_referee();
    if (stats.halted) break;
    if (have_frame && frame->step_ms < stats.last_step_ms) {
      // The server's clock went back: a new match (serve --matches N, --keep-going).
      restart();
      state = controller::TeamState{};
      half = 1;
      ++stats.matches;
    }
    if (!have_frame) stats.matches = 1;
    have_frame = true;
    stats.last_step_ms = frame->step_ms;
    stats.score = frame->score;
    ++stats.frames;

    // The same path as the match loop: filters on the measurements, controllers
    // acting on the state predicted to now + lead.
    const double now = 1e-3 * static_cast<double>(frame->step_ms);
    predictor->Update(frame->ball ? std::optional<Vec2>(frame->ball->pos) : std::nullopt, now);
    for (int i = 0; i < kNumRobots; ++i) {
      filters[i].Update(
          frame->robots[i] ? std::optional<Pose2>(frame->robots[i]->pose) : std::nullopt, now);
    }
    controller::Observation obs;
    obs.time_s = now + lead_s;
    obs.team = opt.team;
    const bool swapped = opt.switch_sides_at_half && half == 2;
    obs.attack_sign = (opt.defends_left != swapped) ? +1 : -1;
    obs.field = cfg.sim.field;
    obs.forecast_dt_s = 1e-3 * static_cast<double>(o.period_ms);
    for (int i = 0; i < kNumRobots; ++i) {
      auto& r = obs.robots[i];
      r.valid = filters[i].initialized() && frame->robots[i].has_value();
      if (r.valid) {
        r.pose = filters[i].PredictAt(obs.time_s);
        r.twist = filters[i].twist();
      }
    }
    if (predictor->initialized()) {
      const BallState b = predictor->PredictAt(obs.time_s);
      obs.ball = {b.pos, b.vel, true};
      obs.ball_forecast =
          predict::Forecast(*predictor, obs.time_s, obs.forecast_dt_s, o.forecast_steps);
    }
    std::array<WheelCommand, kRobotsPerTeam> wheels = strategy.Update(obs, &state);
    for (int id = 0; id < kRobotsPerTeam; ++id) {
      if (!obs.robots[RobotIndex({opt.team, id})].valid) wheels[id] = {};
    }
    if (command_tx.Send(EncodeCommands(opt.team, wheels))) ++stats.commands_sent;
    if (progress) progress(stats);
    if (opt.duration_s > 0 && now >= opt.duration_s) break;
  }
  return stats;
}

}  // namespace sb::net
