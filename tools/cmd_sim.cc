// `soccerbench sim`: the physics demo. Kickoff, six robots chasing the ball
// with a seeded random wander (no controller), referee on; events to stderr,
// one summary to stdout.

#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "sim/demo.h"
#include "sim/sim.h"
#include "tools/commands.h"

namespace sb::tools {
namespace {

struct SimOptions {
  std::uint64_t seed = 1;
  double duration_s = 300.0;  // one 5-minute match (two halves)
  bool json = false;
};

std::string Hex(std::uint64_t v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%016" PRIx64, v);
  return buf;
}

int RunSim(const SimOptions& o) {
  if (!std::isfinite(o.duration_s) || o.duration_s <= 0.0) {
    throw std::invalid_argument("--duration must be a positive number of seconds");
  }
  const std::int64_t ticks = std::llround(o.duration_s / sim::kTickSeconds);
  const sim::SimConfig config;
  sim::Sim world(config);
  sim::DemoDriver driver(config, o.seed);
  int goals = 0, free_balls = 0;
  const auto start = std::chrono::steady_clock::now();
  for (std::int64_t k = 0; k < ticks; ++k) {
    const sim::StepEvents ev = world.Step(driver.Commands(world.state()));
    const WorldState& s = world.state();
    const double t = TickToSeconds(s.tick);
    if (ev.goal_for) {
      ++goals;
      std::fprintf(stderr, "t=%8.3f s  goal for %s (yellow %d - %d blue)\n", t,
                   TeamName(*ev.goal_for), s.score.yellow, s.score.blue);
    }
    if (ev.free_ball) {
      ++free_balls;
      std::fprintf(stderr, "t=%8.3f s  free ball at (%.3f, %.3f)\n", t, s.ball.pos.x, s.ball.pos.y);
    }
    if (ev.half_time) std::fprintf(stderr, "t=%8.3f s  half time\n", t);
    if (ev.full_time) std::fprintf(stderr, "t=%8.3f s  full time\n", t);
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const WorldState& s = world.state();
  if (o.json) {
    nlohmann::json j;
    j["seed"] = o.seed;
    j["duration_s"] = TickToSeconds(ticks);
    j["ticks"] = ticks;
    j["score"] = {{"yellow", s.score.yellow}, {"blue", s.score.blue}};
    j["goals"] = goals;
    j["free_balls"] = free_balls;
    j["final_hash"] = Hex(Hash(s));
    j["wall_s"] = wall_s;
    std::cout << j.dump() << "\n";
  } else {
    std::printf(
        "seed %" PRIu64 ": %.3f s simulated (%" PRId64
        " ticks) in %.3f s wall; score yellow %d - %d blue; %d goals, %d free balls; hash %s\n",
        o.seed, TickToSeconds(ticks), ticks, wall_s, s.score.yellow, s.score.blue, goals,
        free_balls, Hex(Hash(s)).c_str());
  }
  return 0;
}

}  // namespace

void AddSimCommand(CLI::App& app, Handler* run) {
  auto opts = std::make_shared<SimOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sim", "Physics demo: six ball-chasing robots, referee on; prints events and a summary");
  cmd->add_option("--seed", opts->seed, "Random seed (robot wander)")
      ->capture_default_str()
      ->check(SeedCheck());
  cmd->add_option("--duration", opts->duration_s, "Simulated seconds")
      ->capture_default_str()
      ->check(Within(0.001, 86400.0));
  cmd->add_flag("--json", opts->json, "Print the summary as one JSON object");
  cmd->callback([opts, run] { *run = [opts] { return RunSim(*opts); }; });
}

}  // namespace sb::tools
