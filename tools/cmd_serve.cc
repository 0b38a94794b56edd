// `soccerbench serve` and `soccerbench client`: FIRASim / VSSReferee protocol.
// serve plays a match (or scenarios) whose teams may be external programs;
// client plays one of our teams inside a FIRASim-compatible server.
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "bench/bench.h"
#include "bench/progress.h"
#include "bench/scenario_check.h"
#include "io/camera_io.h"
#include "io/files.h"
#include "io/record.h"
#include "io/scenario_io.h"
#include "net/client.h"
#include "net/server.h"
#include "tools/commands.h"

namespace sb::tools {
namespace {

// A side of serve: one of our controllers, or external.
struct Side {
  bool external = false;
  match::ControllerKind kind = match::ControllerKind::kFuzzy;
};

Side ParseSide(const std::string& s, const char* flag) {
  if (s == "external") return {true, match::ControllerKind::kFuzzy};
  const auto k = TryParseChoice<match::ControllerKind>(s);
  if (!k) {
    throw std::invalid_argument(std::string(flag) + ": '" + s + "' is not external | " +
                                ChoiceList<match::ControllerKind>());
  }
  return {false, *k};
}

// "realtime" = 1, "max" = 0 (unpaced), or a factor > 0.
double ParseSpeed(const std::string& s) {
  if (s == "realtime") return 1.0;
  if (s == "max") return 0.0;
  try {
    std::size_t used = 0;
    const double x = std::stod(s, &used);
    if (used == s.size() && std::isfinite(x) && x > 0 && x <= 1e6) return x;
  } catch (const std::exception&) {
  }
  throw std::invalid_argument("--speed: '" + s + "' is not realtime | max | a factor in (0, 1e6]");
}

struct NetArgs {
  std::string interface_addr = "127.0.0.1", vision_addr = "224.0.0.1", command_addr;
  std::string referee_addr = "224.5.23.2", placement_addr = "224.5.23.2";
  int vision_port = 10002, command_port = 20011, referee_port = 10003, placement_port = 10004;
  int port_offset = 0;

  net::Endpoints Endpoints() const {
    net::Endpoints e;
    e.interface_addr = interface_addr;
    e.vision_addr = vision_addr;
    // Commands are unicast to the server: on the interface unless named.
    e.command_addr = command_addr.empty() ? interface_addr : command_addr;
    e.referee_addr = referee_addr;
    e.placement_addr = placement_addr;
    e.vision_port = vision_port;
    e.command_port = command_port;
    e.referee_port = referee_port;
    e.placement_port = placement_port;
    e.port_offset = port_offset;
    e.Validate();
    return e;
  }
};

void AddNetOptions(CLI::App* c, NetArgs* n) {
  c->add_option("--interface", n->interface_addr,
                "interface for multicast and the command socket (default 127.0.0.1: this "
                "machine only)");
  c->add_option("--vision-addr", n->vision_addr, "Environment multicast group (default 224.0.0.1)");
  c->add_option("--vision-port", n->vision_port, "Environment port (default 10002)");
  c->add_option("--command-addr", n->command_addr,
                "address the server takes Packets on (default: the interface)");
  c->add_option("--command-port", n->command_port, "Packet port (default 20011)");
  c->add_option("--referee-addr", n->referee_addr, "VSSRef multicast group (default 224.5.23.2)");
  c->add_option("--referee-port", n->referee_port, "VSSRef_Command port (default 10003)");
  c->add_option("--placement-addr", n->placement_addr,
                "VSSRef_Placement multicast group (default 224.5.23.2)");
  c->add_option("--placement-port", n->placement_port, "VSSRef_Placement port (default 10004)");
  c->add_option("--port-offset", n->port_offset,
                "added to every port, so instances run side by side (default 0)")
      ->check(Within(0, 60000));
}

struct ServeArgs {
  std::string yellow = "external", blue = "fuzzy", speed = "realtime", out, config, camera;
  std::vector<std::string> scenarios;
  std::uint64_t seed = 1;
  double duration_s = 300.0;
  int matches = 1, period_ms = 16, latency_ms = 35, sync_timeout_ms = 200, stoppage_ms = 500;
  match::Mode feed = match::Mode::kTruth;
  bool sync = false, json = false;
  NetArgs net;
};

nlohmann::ordered_json ExternalJson(const net::ServeResult& r, const net::ServeOptions& o) {
  nlohmann::ordered_json ext = nlohmann::ordered_json::object();
  for (int team = 0; team < 2; ++team) {
    if (!o.external[team]) continue;
    const net::TeamCounters& c = r.stats.teams[team];
    ext[TeamName(static_cast<TeamColor>(team))] = {
        {"packets", c.packets},           {"commands", c.commands},    {"dropped", c.dropped},
        {"ignored", c.ignored},           {"saturated", c.saturated},  {"late", c.late},
        {"replacements", c.replacements}, {"placements", c.placements}};
  }
  ext["malformed"] = r.stats.malformed;
  ext["ball_replacements"] = r.stats.ball_replacements;
  ext["frames_sent"] = r.stats.frames_sent;
  ext["referee_commands"] = r.stats.referee_commands;
  ext["stoppages"] = r.stats.stoppages;
  return ext;
}

}  // namespace

void AddServeCommands(CLI::App& app, Handler* run) {
  auto a = std::make_shared<ServeArgs>();
  CLI::App* c = app.add_subcommand(
      "serve", "Play a match for FIRASim / VSSReferee clients (teams' own software)");
  c->add_option("--yellow", a->yellow,
                "yellow (home) side: external | fuzzy | proportional "
                "(default external)");
  c->add_option("--blue", a->blue, "blue (away) side (default fuzzy)");
  auto* o_dur =
      c->add_option("--duration", a->duration_s, "simulated seconds per match (default 300)")
          ->check(Within(0.001, 86400.0));
  c->add_option("--seed", a->seed, "match seed (default 1)")->check(SeedCheck());
  auto* o_matches = c->add_option("--matches", a->matches, "matches in a row (default 1)")
                        ->check(Within(1, 100000));
  c->add_option("--speed", a->speed,
                "realtime (FIRASim's pace), max, or a factor (default "
                "realtime)");
  c->add_flag("--sync", a->sync, "lockstep: each period waits for every external robot's command");
  c->add_option("--sync-timeout-ms", a->sync_timeout_ms,
                "lockstep: wall ms to wait before going on with the last commands (default 200)")
      ->check(Within(1, 60000));
  AddChoiceOption(c, "--feed", &a->feed,
                  "what the Environment carries: the truth, or our camera -> vision -> filters");
  c->add_option("--period-ms", a->period_ms, "simulated ms per frame (default 16, FIRASim's)")
      ->check(Within(1, 1000));
  c->add_option("--latency-ms", a->latency_ms,
                "actuation latency, both sides alike (default 35, as in match)")
      ->check(Within(0, 2000));
  c->add_option("--stoppage-ms", a->stoppage_ms,
                "simulated ms of each kickoff / free-ball stoppage (placements; default 500)")
      ->check(Within(0, 60000));
  c->add_option("--scenario", a->scenarios,
                "play scenario files instead of a match; exit 0 only when all hold")
      ->check(CLI::ExistingFile);
  auto* o_config =
      c->add_option("--config", a->config, "YAML match config (scenario schema, no expect)")
          ->check(CLI::ExistingFile);
  c->add_option("--camera", a->camera,
                "camera YAML (--feed vision), the keys of a camera: block; each key it sets wins "
                "over the config's or scenario's (docs/notes/camera.md)")
      ->check(CLI::ExistingFile);
  c->add_flag("--json", a->json, "print one JSON object per match");
  auto* o_out = c->add_option("--out", a->out, "append one JSONL record per match (for merge)");
  AddNetOptions(c, &a->net);
  c->callback([=] {
    *run = [=]() -> int {
      const Side yellow = ParseSide(a->yellow, "--yellow");
      const Side blue = ParseSide(a->blue, "--blue");
      net::ServeOptions so;
      so.external = {yellow.external, blue.external};
      so.speed = ParseSpeed(a->speed);
      so.sync = a->sync;
      so.sync_timeout_ms = a->sync_timeout_ms;
      so.stoppage_ms = a->stoppage_ms;
      so.endpoints = a->net.Endpoints();
      if (!a->scenarios.empty()) {
        for (const auto* o : {o_matches, o_config, o_out, o_dur}) {
          if (o->count()) {
            throw std::invalid_argument(o->get_name() +
                                        " does not apply to --scenario (the files set the play)");
          }
        }
      }
      if (a->sync && !yellow.external && !blue.external) {
        throw std::invalid_argument("--sync: no side is external, nothing to wait for");
      }
      const match::CameraOverrides camera =
          a->camera.empty() ? match::CameraOverrides{} : io::LoadCameraFile(a->camera);
      auto apply = [&](match::MatchOptions* o) {
        o->camera.MergeFrom(camera);
        o->yellow_controller = yellow.kind;
        o->blue_controller = blue.kind;
        o->mode = a->feed;
        o->period_ms = a->period_ms;
        o->latency_ms = a->latency_ms;
      };
      // Every output is checked before the first match starts.
      std::unique_ptr<std::ofstream> out;
      if (!a->out.empty()) {
        out = std::make_unique<std::ofstream>(a->out, std::ios::app);
        if (!*out) throw std::invalid_argument("--out: cannot open '" + a->out + "' for append");
      }
      auto record_json = [&](const match::MatchOptions& o, std::uint64_t base_seed, int n,
                             const net::ServeResult& r, std::int64_t index) {
        io::Record rec;
        rec.run = io::RunJson(o, base_seed, n, std::nullopt);
        rec.run["serve"] = {{"external", {{"yellow", so.external[0]}, {"blue", so.external[1]}}},
                            {"sync", so.sync},
                            {"stoppage_ms", so.stoppage_ms}};
        rec.result = r.match;
        rec.result.index = index;
        rec.result.home.external = so.external[0];
        rec.result.away.external = so.external[1];
        nlohmann::ordered_json j = io::ToJson(rec);
        j["external"] = ExternalJson(r, so);
        j["timing"]["send_latency_ms_p50"] = r.stats.send_latency_ms_p50;
        j["timing"]["send_latency_ms_p99"] = r.stats.send_latency_ms_p99;
        return j;
      };

      if (!a->scenarios.empty()) {
        bool all = true;
        nlohmann::ordered_json outcomes = nlohmann::ordered_json::array();
        for (const std::string& file : a->scenarios) {
          match::Scenario s = io::LoadScenario(file);
          apply(&s.options);
          const match::MatchConfig cfg = match::BuildMatchConfig(s.options);
          bench::ScenarioProbe probe(s.expect, cfg.sim.field, cfg.sim.robot);
          net::ServeOptions sso = so;
          sso.kickoff_stoppage = false;  // a scenario starts in play
          const net::ServeResult r = net::Serve(cfg, s.seed, sso, &probe);
          const bench::ScenarioOutcome o = bench::Evaluate(s, r.match, probe);
          all = all && o.passed;
          if (a->json) {
            outcomes.push_back({{"scenario", o.name},
                                {"file", file},
                                {"passed", o.passed},
                                {"checks", bench::ChecksJson<nlohmann::ordered_json>(o)},
                                {"record", record_json(s.options, s.seed, 1, r, -1)}});
          } else {
            std::cout << (o.passed ? "PASS" : "FAIL") << "  " << o.name << " [serve, " << a->yellow
                      << " v " << a->blue << "]\n"
                      << bench::ChecksText(o);
          }
        }
        if (a->json) std::cout << outcomes.dump(2) << "\n";
        return all ? 0 : 1;
      }

      match::MatchOptions opt;
      std::uint64_t seed = a->seed;
      if (!a->config.empty()) {
        const io::MatchConfigFile f = io::LoadMatchConfigFile(a->config, opt);
        opt = f.options;
        if (f.seed) seed = *f.seed;
      }
      opt.duration_s = a->duration_s;
      apply(&opt);
      const match::MatchConfig cfg = match::BuildMatchConfig(opt);
      bench::ProgressLine line(a->matches, "matches");
      for (int i = 0; i < a->matches; ++i) {
        const std::uint64_t s = a->matches == 1 ? seed : bench::MatchSeed(seed, i);
        const net::ServeResult r = net::Serve(cfg, s, so);
        const auto j = record_json(opt, seed, a->matches, r, a->matches == 1 ? -1 : i);
        if (out) {
          *out << j.dump() << "\n";
          out->flush();
          if (!*out) throw std::runtime_error("--out: write to '" + a->out + "' failed");
        }
        if (a->json) {
          std::cout << j.dump(2) << "\n";
        } else if (!out) {
          std::cout << io::HumanSummary(r.match);
        }
        line.Tick(std::to_string(r.match.home.goals) + ":" + std::to_string(r.match.away.goals));
      }
      line.Finish();
      return 0;
    };
  });

  auto ca = std::make_shared<net::ClientOptions>();
  auto cn = std::make_shared<NetArgs>();
  auto ctl = std::make_shared<match::ControllerKind>(match::ControllerKind::kFuzzy);
  auto team = std::make_shared<TeamColor>(TeamColor::kYellow);
  auto defends = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  CLI::App* cl =
      app.add_subcommand("client", "Play one of our teams inside FIRASim or any compatible server");
  AddChoiceOption(cl, "--team", team.get(), "our colour");
  AddChoiceOption(cl, "--controller", ctl.get(), "our motion controller");
  cl->add_option("--defends", *defends,
                 "the goal we defend in the first half: left | right (default: yellow left, "
                 "blue right, as serve places them)");
  cl->add_flag("--switch-sides", ca->switch_sides_at_half, "the goals swap at the second half");
  cl->add_option("--lead-ms", ca->lead_ms,
                 "act on the state predicted this far ahead (the server's latency; default 35)")
      ->check(Within(0, 2000));
  cl->add_option("--duration", ca->duration_s, "stop after this simulated time (default: at HALT)")
      ->check(Within(0.0, 86400.0));
  cl->add_option("--idle-timeout-ms", ca->idle_timeout_ms,
                 "stop when no frame comes for this long (default 3000)")
      ->check(Within(1, 600000));
  cl->add_flag("--keep-going", ca->keep_going,
               "play on after HALT (serve --matches N); stops when frames stop coming");
  cl->add_flag("--json", *json, "print the client's counters as JSON");
  AddNetOptions(cl, cn.get());
  cl->callback([=] {
    *run = [=]() -> int {
      net::ClientOptions o = *ca;
      o.team = *team;
      if (defends->empty()) {
        o.defends_left = *team == TeamColor::kYellow;
      } else if (*defends == "left" || *defends == "right") {
        o.defends_left = *defends == "left";
      } else {
        throw std::invalid_argument("--defends: '" + *defends + "' is not left | right");
      }
      o.endpoints = cn->Endpoints();
      match::MatchOptions mo;
      mo.yellow_controller = *ctl;
      mo.blue_controller = *ctl;
      const match::MatchConfig cfg = match::BuildMatchConfig(mo);
      const net::ClientStats s = net::RunClient(cfg, o);
      if (*json) {
        nlohmann::ordered_json j = {{"team", TeamName(o.team)},
                                    {"controller", ChoiceName(*ctl)},
                                    {"matches", s.matches},
                                    {"frames", s.frames},
                                    {"repeated", s.repeated},
                                    {"malformed", s.malformed},
                                    {"commands_sent", s.commands_sent},
                                    {"referee_commands", s.referee_commands},
                                    {"last_step_ms", s.last_step_ms},
                                    {"score", {{"yellow", s.score.yellow}, {"blue", s.score.blue}}},
                                    {"halted", s.halted}};
        std::cout << j.dump(2) << "\n";
      } else {
        std::cout << "client " << TeamName(o.team) << " (" << ChoiceName(*ctl) << "): " << s.frames
                  << " frames, " << s.commands_sent << " command packets, score " << s.score.yellow
                  << " : " << s.score.blue << (s.halted ? ", halted" : "") << "\n";
      }
      return 0;
    };
  });
}

}  // namespace sb::tools
