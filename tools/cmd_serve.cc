// `soccerbench serve` and `soccerbench client`: FIRASim / VSSReferee protocol.
// serve plays a match (or scenarios) whose teams may be external programs;
// client plays one of our teams inside a FIRASim-compatible server.
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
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

// The one global: a signal handler may touch nothing but a lock-free atomic (or a
// volatile sig_atomic_t) of static storage. Serve polls it through ServeHooks::stop.
std::atomic<bool> interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void OnInterrupt(int) { interrupted.store(true); }

// Ctrl-C ends the match cleanly (a partial record, exit 130) while this lives.
class InterruptScope {
 public:
  InterruptScope() {
    interrupted.store(false);
    previous_ = std::signal(SIGINT, OnInterrupt);
  }
  ~InterruptScope() { std::signal(SIGINT, previous_); }
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  void (*previous_)(int);
};

// The exit code of an interrupted run (128 + SIGINT, as a shell reports it).
constexpr int kInterruptedExit = 130;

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
  double wait_s = 30.0;
  match::Mode feed = match::Mode::kTruth;
  bool sync = false, json = false, strict = false;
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

// "yellow external, blue fuzzy".
std::string SidesText(const net::ServeOptions& o, const match::MatchOptions& m) {
  auto side = [&](int team, match::ControllerKind k) {
    return std::string(TeamName(static_cast<TeamColor>(team))) + " " +
           (o.external[team] ? "external" : ChoiceName(k));
  };
  return side(0, m.yellow_controller) + ", " + side(1, m.blue_controller);
}

// The line at the end of a match: score, sides, frames, commands received.
std::string EndLine(const net::ServeResult& r, const net::ServeOptions& o,
                    const match::MatchOptions& m) {
  char head[96];
  std::snprintf(head, sizeof head, "%s at %.1f s: %d : %d (",
                r.end == net::ServeEnd::kInterrupted ? "interrupted" : "ended", r.played_s,
                r.match.home.goals, r.match.away.goals);
  std::string line = std::string(head) + SidesText(o, m) + "), " +
                     std::to_string(r.stats.frames_sent) + " frames sent";
  for (int team = 0; team < 2; ++team) {
    if (!o.external[team]) continue;
    const net::TeamCounters& c = r.stats.teams[team];
    line += ", " + std::string(TeamName(static_cast<TeamColor>(team))) + " " +
            std::to_string(c.commands) + " commands in " + std::to_string(c.packets) +
            " packets (" + std::to_string(c.late) + " late)";
  }
  return line;
}

// Lockstep with nobody there: which side, which port, what to check.
std::string NoTeamLine(const net::ServeResult& r, const net::Endpoints& e, double wait_s) {
  char b[512];
  std::snprintf(b, sizeof b,
                "serve: no %s commands on %s:%d within %g s (--wait-s): is the team's software "
                "running, sending to that port (--port-offset %d)?",
                TeamName(r.silent), e.command_addr.c_str(), e.command_port + e.port_offset, wait_s,
                e.port_offset);
  return b;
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
  c->add_option("--wait-s", a->wait_s,
                "wall s to wait for each external team's first command; with --sync a team "
                "silent by then ends serve with exit 1 (default 30)")
      ->check(Within(0.1, 86400.0));
  c->add_flag("--strict", a->strict,
              "exit 3 on a plausibility warning (--feed vision found rates; records written)");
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
      so.wait_ms = static_cast<int>(std::lround(1e3 * a->wait_s));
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
      // Every output is checked before the first match starts (as match's and bench's):
      // its folder, a regular file, not an input. An existing file is opened at once
      // (appended to, so it must be writable); a new one at the first record, so a
      // run that plays nothing leaves none.
      std::unique_ptr<std::ofstream> out;
      if (!a->out.empty()) {
        io::CheckOutputPath("--out", a->out, {a->config, a->camera});
        std::error_code ec;
        if (std::filesystem::exists(io::WriteTarget(a->out), ec)) {
          out = std::make_unique<std::ofstream>(a->out, std::ios::app);
          if (!*out) {
            throw io::ConfigError("--out " + a->out + ": cannot be opened for append");
          }
        }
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
        nlohmann::ordered_json j = io::ToJson(rec);
        // An interrupted match: what was played, marked so it is not taken for a whole one.
        if (r.end == net::ServeEnd::kInterrupted) {
          j["partial"] = true;
          j["played_s"] = r.played_s;
        }
        j["external"] = ExternalJson(r, so);
        j["timing"]["send_latency_ms_p50"] = r.stats.send_latency_ms_p50;
        j["timing"]["send_latency_ms_p99"] = r.stats.send_latency_ms_p99;
        return j;
      };

      InterruptScope on_interrupt;
      // The sides it waits for go to stderr once the sockets are bound.
      net::ServeHooks hooks;
      hooks.notice = [](const std::string& l) { std::fprintf(stderr, "serve: %s\n", l.c_str()); };
      hooks.stop = &interrupted;
      auto mark = [&](net::ServeResult* r) {
        r->match.home.external = so.external[0];
        r->match.away.external = so.external[1];
      };
      auto warn = [](const net::ServeResult& r) {
        for (const std::string& w : r.match.warnings) {
          std::fprintf(stderr, "serve: warning: %s\n", w.c_str());
        }
      };
      bool warned = false;
      if (!yellow.external && !blue.external) {
        std::fprintf(stderr, "serve: no external side; vision on %s:%d (port offset %d)\n",
                     so.endpoints.vision_addr.c_str(),
                     so.endpoints.vision_port + so.endpoints.port_offset, so.endpoints.port_offset);
      }

      if (!a->scenarios.empty()) {
        bool all = true;
        nlohmann::ordered_json outcomes = nlohmann::ordered_json::array();
        int code = 0;
        for (const std::string& file : a->scenarios) {
          match::Scenario s = io::LoadScenario(file);
          apply(&s.options);
          const match::MatchConfig cfg = match::BuildMatchConfig(s.options);
          bench::ScenarioProbe probe(s.expect, cfg.sim.field, cfg.sim.robot);
          net::ServeOptions sso = so;
          sso.kickoff_stoppage = false;  // a scenario starts in play
          net::ServeResult r = net::Serve(cfg, s.seed, sso, &probe, hooks);
          mark(&r);
          // A scenario cut short proves nothing either way: it is not judged.
          if (r.end == net::ServeEnd::kNoTeam) {
            std::fprintf(stderr, "%s\n", NoTeamLine(r, so.endpoints, a->wait_s).c_str());
            code = 1;
            break;
          }
          if (r.end == net::ServeEnd::kInterrupted) {
            std::fprintf(stderr, "serve: interrupted in %s at %.1f s, not judged\n", file.c_str(),
                         r.played_s);
            code = kInterruptedExit;
            break;
          }
          warn(r);
          warned = warned || !r.match.warnings.empty();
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
        if (code != 0) return code;
        if (!all) return 1;
        return a->strict && warned ? 3 : 0;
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
      for (int i = 0; i < a->matches; ++i) {
        const std::uint64_t s = a->matches == 1 ? seed : bench::MatchSeed(seed, i);
        // A progress line on a terminal: simulated time, score, frames, packets.
        bench::ProgressLine line(static_cast<int>(std::ceil(opt.duration_s)), "simulated s");
        net::ServeHooks h = hooks;
        if (i > 0) h.notice = {};  // the sides were told at the first match
        const std::string prefix = a->matches == 1 ? ""
                                                   : "match " + std::to_string(i + 1) + "/" +
                                                         std::to_string(a->matches) + "  ";
        if (line.enabled()) {
          h.progress = [&](const net::ServeProgress& p) {
            line.Tick(prefix + "score " + std::to_string(p.score.yellow) + ":" +
                      std::to_string(p.score.blue) + ", " + std::to_string(p.frames) + " frames, " +
                      std::to_string(p.packets) + " packets");
          };
        }
        net::ServeResult r = net::Serve(cfg, s, so, nullptr, h);
        line.Finish();
        mark(&r);
        if (r.end == net::ServeEnd::kNoTeam) {
          std::fprintf(stderr, "%s\n", NoTeamLine(r, so.endpoints, a->wait_s).c_str());
          return 1;  // nothing was played: no record
        }
        const auto j = record_json(opt, seed, a->matches, r, a->matches == 1 ? -1 : i);
        if (!a->out.empty()) {
          if (!out) {
            out = std::make_unique<std::ofstream>(a->out, std::ios::app);
            if (!*out) throw std::runtime_error("--out: cannot open '" + a->out + "'");
          }
          *out << j.dump() << "\n";
          out->flush();
          if (!*out) throw std::runtime_error("--out: write to '" + a->out + "' failed");
        }
        if (a->json) {
          std::cout << j.dump(2) << "\n";
        } else if (a->out.empty()) {
          std::cout << io::HumanSummary(r.match);
        }
        std::fprintf(stderr, "serve: %s%s\n", prefix.c_str(), EndLine(r, so, opt).c_str());
        warn(r);
        warned = warned || !r.match.warnings.empty();
        if (r.end == net::ServeEnd::kInterrupted) return kInterruptedExit;
      }
      return a->strict && warned ? 3 : 0;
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
