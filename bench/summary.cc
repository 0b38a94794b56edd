#include "bench/summary.h"

#include <algorithm>
#include <cmath>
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
  s.goals_per_match = MeanConfidence(goals);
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

json CiJson(const MeanCi& m) {
  return {{"n", m.n}, {"mean", R(m.mean)}, {"sd", R(m.sd)}, {"ci95", {R(m.lo), R(m.hi)}}};
}

json SideJson(const SideSummary& s) {
  return {{"controller", s.external ? "external" : ChoiceName(s.controller)},
          {"goals", s.goals},
          {"goals_per_match", CiJson(s.goals_per_match)},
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
  s.difference = PairedDifference(gh, ga);
  s.home_wdl = CountWinDrawLoss(gh, ga);
  return s;
}

json ToJson(const BenchSummary& s) {
  json j = {{"matches", s.matches},
            {"home", SideJson(s.home)},
            {"away", SideJson(s.away)},
            {"difference_home_minus_away", CiJson(s.difference)},
            {"home_wins", s.home_wdl.wins},
            {"draws", s.home_wdl.draws},
            {"home_losses", s.home_wdl.losses}};
  j["missing_indices"] = s.missing;
  // Only when there are some, so the summaries of plausible runs stay byte for byte.
  if (s.warned > 0) j["matches_with_warnings"] = s.warned;
  return j;
}

std::string HumanSummary(const BenchSummary& s) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(2);
  o << s.matches << " matches\n";
  auto side = [&](const char* label, const SideSummary& t) {
    o << "  " << label << " " << (t.external ? "external" : ChoiceName(t.controller)) << ": "
      << t.goals << " goals, " << t.goals_per_match.mean << " per match (95 % CI "
      << t.goals_per_match.lo << " .. " << t.goals_per_match.hi << "), shots " << t.shots
      << ", on target " << t.shots_on_target << " (accuracy " << 100.0 * t.shot_accuracy
      << " %), possession " << 100.0 * t.possession << " %\n";
  };
  side("home", s.home);
  side("away", s.away);
  o << "  difference (home - away): " << s.difference.mean << " goals per match (95 % CI "
    << s.difference.lo << " .. " << s.difference.hi << ")\n";
  o << "  home W/D/L: " << s.home_wdl.wins << "/" << s.home_wdl.draws << "/" << s.home_wdl.losses
    << "\n";
  if (!s.missing.empty()) o << "  warning: " << s.missing.size() << " match indices missing\n";
  if (s.warned > 0) {
    o << "  warning: " << s.warned << " of " << s.matches
      << " matches with implausible vision (found rates; their records' \"warnings\")\n";
  }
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
