#include "bench/summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace sb::bench {
namespace {

using json = nlohmann::ordered_json;
using match::TeamResult;

double R(double v) { return std::isfinite(v) ? std::round(v * 1e6) / 1e6 : 0.0; }

SideSummary Side(const std::vector<const TeamResult*>& teams, const std::vector<double>& goals) {
  SideSummary s;
  if (!teams.empty()) {
    s.controller = teams.front()->controller;
    s.external = teams.front()->external;
  }
  s.goals_per_match = ForReport(CountRate(goals));
  double pos = 0.0;
  for (const TeamResult* t : teams) {
    s.goals += t->goals;
    s.shots += t->shots;
    s.shots_on_target += t->shots_on_target;
    pos += t->possession;
  }
  s.possession = pos / static_cast<double>(teams.size());
  if (s.shots > 0) {
    s.shot_accuracy = static_cast<double>(s.shots_on_target) / s.shots;
    s.conversion = static_cast<double>(s.goals) / s.shots;
  }
  return s;
}

// Names of the two intervals in the JSON (docs/notes/match.md, "Benchmark statistics").
constexpr const char* kCountMethod = "quasi_poisson_exact";
constexpr const char* kPairedMethod = "paired_t";

std::string Num(const char* fmt, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

json SideJson(const SideSummary& s) {
  return {{"controller", s.external ? "external" : ChoiceName(s.controller)},
          {"goals", s.goals},
          {"goals_per_match", IntervalJson(s.goals_per_match, kCountMethod)},
          {"shots", s.shots},
          {"shots_on_target", s.shots_on_target},
          {"shot_accuracy", R(s.shot_accuracy)},
          {"conversion", R(s.conversion)},
          {"possession", R(s.possession)},
          {"halves_kicked_off", s.halves_kicked_off}};
}

}  // namespace

BenchSummary Summarize(std::vector<MatchResult> records) {
  if (records.empty()) throw std::invalid_argument("no match records to summarise");
  std::sort(records.begin(), records.end(),
            [](const MatchResult& a, const MatchResult& b) { return a.index < b.index; });
  for (std::size_t i = 1; i < records.size(); ++i) {
    if (records[i].index == records[i - 1].index) {
      throw std::invalid_argument("match index " + std::to_string(records[i].index) +
                                  " appears twice (overlapping shards?)");
    }
  }
  BenchSummary s;
  s.matches = static_cast<int>(records.size());
  s.duration_s = records.front().duration_s;
  s.mode = records.front().mode;
  std::vector<const TeamResult*> home, away;
  std::vector<double> gh, ga;
  int kick_home = 0, kick_away = 0;
  for (const auto& r : records) {
    if (r.home.controller != records.front().home.controller ||
        r.away.controller != records.front().away.controller ||
        r.home.external != records.front().home.external ||
        r.away.external != records.front().away.external) {
      throw std::invalid_argument("records mix different controller pairings");
    }
    if (r.mode != records.front().mode || r.duration_s != records.front().duration_s) {
      throw std::invalid_argument("records mix different modes or match durations");
    }
    for (TeamColor k : r.half_kickoffs) ++(k == r.home.color ? kick_home : kick_away);
    home.push_back(&r.home);
    away.push_back(&r.away);
    gh.push_back(r.home.goals);
    ga.push_back(r.away.goals);
    if (!r.warnings.empty()) ++s.warned;
  }
  s.home = Side(home, gh);
  s.away = Side(away, ga);
  s.home.halves_kicked_off = kick_home;
  s.away.halves_kicked_off = kick_away;
  s.difference = ForReport(PairedDifference(gh, ga));
  s.home_wdl = CountWinDrawLoss(gh, ga);
  return s;
}

json ToJson(const BenchSummary& s) {
  json j = {{"matches", s.matches},
            {"home", SideJson(s.home)},
            {"away", SideJson(s.away)},
            {"difference_home_minus_away", IntervalJson(s.difference, kPairedMethod)},
            {"home_wins", s.home_wdl.wins},
            {"draws", s.home_wdl.draws},
            {"home_losses", s.home_wdl.losses},
            {"partial", s.partial},
            {"missing", s.missing.size()}};
  j["missing_indices"] = s.missing;
  // Only when there are some, so the summaries of plausible runs stay byte for byte.
  if (s.warned > 0) j["matches_with_warnings"] = s.warned;
  if (!s.builds.empty()) {
    j["mixed_builds"] = true;
    j["builds"] = s.builds;
  }
  return j;
}

void SetCi95(const MeanCi& m, json* j, bool round) {
  if (m.shown) {
    (*j)["ci95"] = round ? json{R(m.lo), R(m.hi)} : json{m.lo, m.hi};
  } else {
    (*j)["ci95"] = nullptr;
    (*j)["ci_note"] = kSmallNNote;
  }
}

json IntervalJson(const MeanCi& m, const char* method) {
  json j = {{"n", m.n}, {"mean", R(m.mean)}, {"sd", R(m.sd)}};
  SetCi95(m, &j, true);
  j["ci_method"] = method;
  return j;
}

std::string IntervalText(const MeanCi& m, const char* num) {
  if (!m.shown) return Num(num, m.mean) + " (" + kSmallNNote + ")";
  return Num(num, m.mean) + " [" + Num(num, m.lo) + ", " + Num(num, m.hi) + "]";
}

std::string MixedBuildsText(const std::vector<json>& builds) {
  if (builds.empty()) return "";
  std::string t = "  Mixed builds (--allow-mixed-builds): the records are of " +
                  std::to_string(builds.size()) + " builds:\n";
  for (const json& b : builds) {
    t += "    " + (b.is_null() ? std::string("unknown (records without run.build)") : b.dump()) +
         "\n";
  }
  return t;
}

std::string HumanSummary(const BenchSummary& s) {
  std::ostringstream o;
  o << s.matches << " matches of " << Num("%g", s.duration_s) << " s, " << ChoiceName(s.mode)
    << " mode"
    << (s.partial
            ? " (partial: " + std::to_string(s.missing.size()) + " of the run's matches missing)"
            : std::string())
    << "\n";
  char line[256];
  std::snprintf(line, sizeof line, "  %-20s %6s  %-24s %6s %10s %9s %11s %11s %10s\n", "side",
                "goals", "goals/match [95 % CI]", "shots", "on target", "accuracy", "conversion",
                "possession", "kick-offs");
  o << line;
  auto side = [&](const char* label, const SideSummary& t) {
    const std::string name =
        std::string(label) + " " + (t.external ? "external" : ChoiceName(t.controller));
    std::snprintf(
        line, sizeof line, "  %-20s %6d  %-24s %6d %10d %7.1f %% %9.1f %% %9.1f %% %10d\n",
        name.c_str(), t.goals, IntervalText(t.goals_per_match).c_str(), t.shots, t.shots_on_target,
        100.0 * t.shot_accuracy, 100.0 * t.conversion, 100.0 * t.possession, t.halves_kicked_off);
    o << line;
  };
  side("home", s.home);
  side("away", s.away);
  o << "  Goals per match: exact Poisson interval (widened when overdispersed); accuracy = on "
       "target / shots, conversion = goals / shots; kick-offs = halves kicked off.\n";
  o << "  Home - away: " << IntervalText(s.difference, "%+.2f")
    << " goals/match (paired t 95 % CI). Home won " << s.home_wdl.wins << ", drew "
    << s.home_wdl.draws << " and lost " << s.home_wdl.losses << " of " << s.matches
    << " matches.\n";
  if (!s.missing.empty()) {
    o << "  " << s.missing.size() << " of the run's matches are missing (first index "
      << s.missing.front() << ").\n";
  }
  if (s.warned > 0) {
    o << "  Warning: " << s.warned << " of " << s.matches
      << " matches had implausible vision (found rates; their records' \"warnings\").\n";
  }
  o << MixedBuildsText(s.builds);
  return o.str();
}

std::pair<int, int> ParseShard(const std::string& s) {
  const auto slash = s.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("");
    std::size_t p1 = 0, p2 = 0;
    const int i = std::stoi(s.substr(0, slash), &p1);
    const int n = std::stoi(s.substr(slash + 1), &p2);
    if (p1 != slash || p2 != s.size() - slash - 1 || n < 1 || i < 0 || i >= n) {
      throw std::invalid_argument("");
    }
    return {i, n};
  } catch (const std::exception&) {
    throw std::invalid_argument("--shard '" + s + "': expected i/N with 0 <= i < N");
  }
}

}  // namespace sb::bench
