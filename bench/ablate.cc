#include "bench/ablate.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "bench/drill.h"
#include "bench/stats.h"
#include "bench/summary.h"
#include "common/hash.h"
#include "io/files.h"

namespace sb::bench {
namespace {

using nlohmann::ordered_json;

// A level's JSON value: a number or boolean where the YAML scalar is one, else its text.
ordered_json LevelJson(const io::AblationFactor& f, std::size_t k) {
  const YAML::Node& v = f.values[k];
  if (v.IsScalar()) {
    double x = 0.0;
    bool b = false;
    if (YAML::convert<double>::decode(v, x) && f.labels[k] != "true" && f.labels[k] != "false") {
      return x;
    }
    if (YAML::convert<bool>::decode(v, b)) return b;
  }
  return f.labels[k];
}

// {"mean", "ci95", "n"}; below kMinIntervalN "ci95" is null with "ci_note" (as the bench's).
ordered_json Ci(const MeanCi& m) {
  ordered_json j = {{"mean", m.mean}, {"ci95", nullptr}, {"n", m.n}};
  SetCi95(m, &j);
  return j;
}

ordered_json LevelsJson(const io::AblationDesign& d, const std::vector<int>& lv) {
  ordered_json j = ordered_json::object();
  for (std::size_t i = 0; i < d.factors.size(); ++i) {
    j[d.factors[i].name] = LevelJson(d.factors[i], static_cast<std::size_t>(lv[i]));
  }
  return j;
}

ordered_json DesignJson(const io::AblationDesign& d) {
  ordered_json factors = ordered_json::array();
  for (const io::AblationFactor& f : d.factors) {
    ordered_json levels = ordered_json::array();
    for (std::size_t k = 0; k < f.labels.size(); ++k) levels.push_back(LevelJson(f, k));
    factors.push_back({{"name", f.name}, {"levels", levels}});
  }
  const match::MatchOptions& o = d.cells.front().options;
  return {{"file", d.file},
          {"hash", HashHex(d.content_hash)},
          {"description", d.description},
          {"test", d.test_label},
          {"reference", d.reference_label},
          {"matches_per_cell", d.matches},
          {"seed", d.seed},
          {"duration_s", o.duration_s},
          {"full_factorial", d.full_factorial},
          {"factors", factors}};
}

// Cells keyed by their levels (to find the cells that differ in one factor only).
std::map<std::vector<int>, std::size_t> CellIndex(const io::AblationDesign& d) {
  std::map<std::vector<int>, std::size_t> m;
  for (std::size_t c = 0; c < d.cells.size(); ++c) m[d.cells[c].levels] = c;
  return m;
}

// Mean over units of the per-unit mean of `contrast` over the cell groups given.
// Each group is a list of (cell, sign) whose signed sum is one contrast.
ordered_json Contrast(const CellValues& v,
                      const std::vector<std::vector<std::pair<std::size_t, double>>>& groups) {
  if (groups.empty() || v.units.empty()) return nullptr;
  std::vector<double> per_unit(v.units.size(), 0.0);
  for (std::size_t u = 0; u < v.units.size(); ++u) {
    double sum = 0.0;
    for (const auto& g : groups) {
      for (const auto& [c, sign] : g) sum += sign * v.values[c][u];
    }
    per_unit[u] = sum / static_cast<double>(groups.size());
  }
  const MeanCi m = ForReport(MeanConfidence(per_unit));
  ordered_json j = {
      {"mean", m.mean}, {"ci95", nullptr}, {"units", m.n}, {"cell_pairs", groups.size()}};
  SetCi95(m, &j);
  return j;
}

// Paired per-unit values of the cells, restricted to units every cell has.
CellValues Align(const std::vector<std::map<std::int64_t, double>>& per_cell) {
  CellValues v;
  if (per_cell.empty()) return v;
  for (const auto& [u, x] : per_cell.front()) {
    bool all = true;
    for (const auto& m : per_cell) all = all && m.count(u);
    if (all) v.units.push_back(u);
  }
  for (const auto& m : per_cell) {
    std::vector<double> row;
    for (std::int64_t u : v.units) row.push_back(m.at(u));
    v.values.push_back(row);
  }
  return v;
}

}  // namespace

BenchOptions CellBench(const AblateOptions& a, std::size_t k) {
  BenchOptions b;
  b.match = a.design.cells.at(k).options;
  b.matches = a.design.matches;
  b.jobs = a.jobs;
  b.seed = a.design.seed;
  b.shard_index = a.shard_index;
  b.shard_count = a.shard_count;
  b.config_hash = a.design.content_hash;  // another design's cell is another run
  b.check_invariants = a.check_invariants;
  b.allow_mixed_builds = a.allow_mixed_builds;
  return b;
}

std::string CellFile(const AblateOptions& a, std::size_t k) {
  char name[64];
  if (a.shard_count > 1) {
    std::snprintf(name, sizeof name, "cell-%02zu.shard-%dof%d.jsonl", k, a.shard_index,
                  a.shard_count);
  } else {
    std::snprintf(name, sizeof name, "cell-%02zu.jsonl", k);
  }
  return (std::filesystem::path(a.out_dir) / name).string();
}

std::vector<std::vector<match::MatchResult>> RunAblation(const AblateOptions& a,
                                                         const AblateProgress& progress,
                                                         std::vector<io::json>* builds) {
  namespace fs = std::filesystem;
  const io::AblationDesign& d = a.design;
  const int per_cell =
      static_cast<int>(ShardIndices(d.matches, a.shard_index, a.shard_count).size());
  const int total = per_cell * static_cast<int>(d.cells.size());
  if (!a.out_dir.empty()) {
    // The manifest ties the folder to one design: cells of two designs never mix.
    std::error_code ec;
    fs::create_directories(a.out_dir, ec);
    if (!fs::is_directory(a.out_dir))
      throw io::ConfigError("--out " + a.out_dir + ": not a folder");
    const std::string manifest = (fs::path(a.out_dir) / "design.json").string();
    ordered_json mine = {{"design", d.file},
                         {"hash", HashHex(d.content_hash)},
                         {"cells", d.cells.size()},
                         {"matches_per_cell", d.matches}};
    if (fs::exists(manifest)) {
      const nlohmann::json old = nlohmann::json::parse(io::ReadInputFile(manifest, 1 << 20),
                                                       nullptr, /*allow_exceptions=*/false);
      if (old.is_discarded() || old.value("hash", "") != mine["hash"] ||
          old.value("matches_per_cell", -1) != d.matches) {
        throw io::ConfigError(manifest + ": the folder holds another design's cells (" +
                              (old.is_discarded()
                                   ? std::string("unreadable")
                                   : old.value("design", "?") + ", " + old.value("hash", "?")) +
                              "); use another --out");
      }
      if (!a.resume && a.shard_count == 1) {
        throw io::ConfigError(a.out_dir + ": holds a run of this design; --resume continues it");
      }
    } else {
      io::WriteFileAtomic(manifest, mine.dump(2) + "\n");
    }
  }
  std::vector<std::vector<match::MatchResult>> out;
  int done = 0;
  for (std::size_t k = 0; k < d.cells.size(); ++k) {
    const BenchOptions b = CellBench(a, k);
    const RecordSink tick = [&](const io::Record&) {
      ++done;
      if (progress) progress(done, total);
    };
    if (a.out_dir.empty()) {
      out.push_back(RunBench(b, tick));
    } else {
      BenchFileRun r = RunBenchToFile(b, CellFile(a, k), a.resume, tick);
      if (builds) {
        for (const io::json& x : r.builds) {
          if (std::find(builds->begin(), builds->end(), x) == builds->end()) builds->push_back(x);
        }
      }
      done += r.reused;
      if (progress && r.reused) progress(done, total);
      out.push_back(std::move(r.results));
    }
  }
  return out;
}

std::vector<std::vector<match::MatchResult>> GroupAblationRecords(
    const AblateOptions& a, const std::vector<SourcedRecord>& records,
    std::vector<std::vector<std::int64_t>>* missing) {
  const io::AblationDesign& d = a.design;
  std::vector<io::json> runs;
  // Shards of a cell share its run identity (it names no shard).
  // Their builds are the records' own, compared among them (CheckBuilds), not this one's.
  for (std::size_t k = 0; k < d.cells.size(); ++k) {
    runs.push_back(io::RunProper(RunIdentity(CellBench(a, k))));
  }
  std::vector<std::vector<SourcedRecord>> by_cell(d.cells.size());
  for (const SourcedRecord& r : records) {
    std::size_t k = 0;
    const io::json proper = io::RunProper(r.record.run);
    while (k < runs.size() && proper != runs[k]) ++k;
    if (k == runs.size()) {
      throw io::ConfigError(r.where + ": not a record of any cell of " + d.file +
                            " (another design, build or --matches)");
    }
    by_cell[k].push_back(r);
  }
  std::vector<std::vector<match::MatchResult>> out;
  if (missing) missing->clear();
  for (std::size_t k = 0; k < d.cells.size(); ++k) {
    const std::vector<std::int64_t> absent = CheckRecords(by_cell[k], &runs[k]);
    if (missing) missing->push_back(absent);
    std::vector<match::MatchResult> res;
    for (SourcedRecord& s : by_cell[k]) res.push_back(s.record.result);
    std::sort(res.begin(), res.end(),
              [](const auto& x, const auto& y) { return x.index < y.index; });
    out.push_back(std::move(res));
  }
  if (!a.allow_mixed_builds) CheckBuilds(records);
  return out;
}

ordered_json EffectsJson(const io::AblationDesign& d, const CellValues& v) {
  const auto index = CellIndex(d);
  ordered_json effects = ordered_json::array();
  for (std::size_t f = 0; f < d.factors.size(); ++f) {
    const io::AblationFactor& fac = d.factors[f];
    for (std::size_t l = 1; l < fac.labels.size(); ++l) {
      // Every pair of cells equal but for this factor, at level l against level 0.
      std::vector<std::vector<std::pair<std::size_t, double>>> groups;
      for (const io::AblationCell& c : d.cells) {
        if (c.levels[f] != 0) continue;
        std::vector<int> other = c.levels;
        other[f] = static_cast<int>(l);
        const auto it = index.find(other);
        if (it != index.end()) groups.push_back({{it->second, 1.0}, {index.at(c.levels), -1.0}});
      }
      ordered_json e = {
          {"factor", fac.name}, {"level", LevelJson(fac, l)}, {"vs", LevelJson(fac, 0)}};
      const ordered_json c = Contrast(v, groups);
      if (c.is_null()) {
        e["mean"] = nullptr;
        e["ci95"] = nullptr;
        e["note"] = "no two cells differ in this factor only";
      } else {
        for (const auto& [k, x] : c.items()) e[k] = x;
      }
      effects.push_back(e);
    }
  }
  ordered_json inter = ordered_json::array();
  if (d.full_factorial) {
    for (std::size_t a = 0; a < d.factors.size(); ++a) {
      for (std::size_t b = a + 1; b < d.factors.size(); ++b) {
        const io::AblationFactor& fa = d.factors[a];
        const io::AblationFactor& fb = d.factors[b];
        for (std::size_t la = 1; la < fa.labels.size(); ++la) {
          for (std::size_t lb = 1; lb < fb.labels.size(); ++lb) {
            // (a, b) - (a, b0) - (a0, b) + (a0, b0) over every level of the others.
            std::vector<std::vector<std::pair<std::size_t, double>>> groups;
            for (const io::AblationCell& c : d.cells) {
              if (c.levels[a] != 0 || c.levels[b] != 0) continue;
              auto at = [&](int xa, int xb) {
                std::vector<int> lv = c.levels;
                lv[a] = xa, lv[b] = xb;
                return index.at(lv);
              };
              const int ia = static_cast<int>(la), ib = static_cast<int>(lb);
              groups.push_back(
                  {{at(ia, ib), 1.0}, {at(ia, 0), -1.0}, {at(0, ib), -1.0}, {at(0, 0), 1.0}});
            }
            ordered_json e = {{"factors", {fa.name, fb.name}},
                              {"levels", {LevelJson(fa, la), LevelJson(fb, lb)}},
                              {"vs", {LevelJson(fa, 0), LevelJson(fb, 0)}}};
            const ordered_json c = Contrast(v, groups);  // kept: items() refers into it
            for (const auto& [k, x] : c.items()) e[k] = x;
            inter.push_back(e);
          }
        }
      }
    }
  }
  return {{"effects", effects}, {"interactions", d.full_factorial ? inter : ordered_json(nullptr)}};
}

ordered_json AblationReport(const io::AblationDesign& d,
                            const std::vector<std::vector<match::MatchResult>>& cells) {
  ordered_json j = {{"design", DesignJson(d)}, {"measure", "goals per match (test - reference)"}};
  std::vector<std::map<std::int64_t, double>> diff(cells.size());
  ordered_json list = ordered_json::array();
  for (std::size_t c = 0; c < cells.size(); ++c) {
    std::vector<double> gf, ga;
    for (const match::MatchResult& r : cells[c]) {
      gf.push_back(r.home.goals);
      ga.push_back(r.away.goals);
      diff[c][r.index] = r.home.goals - r.away.goals;
    }
    ordered_json e = {
        {"cell", c}, {"levels", LevelsJson(d, d.cells[c].levels)}, {"matches", cells[c].size()}};
    if (cells[c].empty()) {
      e["goals_for"] = e["goals_against"] = e["difference"] = nullptr;
    } else {
      // Goals are counts (an interval never below 0); the difference is paired t.
      e["goals_for"] = Ci(ForReport(CountRate(gf)));
      e["goals_against"] = Ci(ForReport(CountRate(ga)));
      e["difference"] = Ci(ForReport(PairedDifference(gf, ga)));
    }
    list.push_back(e);
  }
  j["cells"] = list;
  const ordered_json eff = EffectsJson(d, Align(diff));
  j["effects"] = eff["effects"];
  j["interactions"] = eff["interactions"];
  return j;
}

nlohmann::ordered_json RunAblationDrill(const io::AblationDesign& d, AblateDrill drill, int trials,
                                        int jobs, Plant plant, const AblateProgress& progress) {
  ordered_json j = {{"design", DesignJson(d)}, {"drill", ChoiceName(drill)}, {"trials", trials}};
  if (drill == AblateDrill::kPosture) j["plant"] = ChoiceName(plant);
  std::vector<std::map<std::int64_t, double>> time(d.cells.size()), success(d.cells.size());
  ordered_json list = ordered_json::array();
  for (std::size_t c = 0; c < d.cells.size(); ++c) {
    const match::MatchOptions& o = d.cells[c].options;
    const DrillEntry entry{"cell", o.yellow_controller, o.settings[0]};
    ordered_json e = {{"cell", c}, {"levels", LevelsJson(d, d.cells[c].levels)}};
    std::vector<double> times;
    int ok = 0;
    if (drill == AblateDrill::kPosture) {
      PostureOptions p;
      p.plant = plant;
      p.trials = trials;
      p.jobs = jobs;
      p.seed = d.seed;  // the same placements in every cell
      p.entries = {entry};
      p.base = o;
      const auto res = RunPostureDrill(p).at(0);
      for (std::size_t k = 0; k < res.size(); ++k) {
        times.push_back(res[k].time_s);  // the limit when not reached
        time[c][static_cast<std::int64_t>(k)] = res[k].time_s;
        success[c][static_cast<std::int64_t>(k)] = res[k].reached ? 1.0 : 0.0;
        ok += res[k].reached ? 1 : 0;
      }
      const Interval p50 = QuantileInterval(times, 0.5);
      e["time_to_posture_s"] = {{"p50", p50.estimate},
                                {"p50_ci95", {p50.lo, p50.hi}},
                                {"mean", MeanConfidence(times).mean}};
    } else {
      DrillOptions s;
      s.mode = o.mode;
      s.trials = trials;
      s.jobs = jobs;
      s.seed = d.seed;
      s.entries = {entry};
      s.base = o;
      const DrillResult r = RunDrill(s).at(0);
      for (std::size_t k = 0; k < r.success.size(); ++k) {
        success[c][static_cast<std::int64_t>(k)] = r.success[k] ? 1.0 : 0.0;
      }
      ok = r.goals;
    }
    const Interval w = Wilson(ok, trials);
    e["success_rate"] = {{"rate", w.estimate}, {"ci95", {w.lo, w.hi}}, {"trials", trials}};
    list.push_back(e);
    if (progress) progress(static_cast<int>(c + 1), static_cast<int>(d.cells.size()));
  }
  j["cells"] = list;
  if (drill == AblateDrill::kPosture) {
    const ordered_json t = EffectsJson(d, Align(time));
    j["effects_time_s"] = t["effects"];
    j["interactions_time_s"] = t["interactions"];
  }
  const ordered_json s = EffectsJson(d, Align(success));
  j["effects_success"] = s["effects"];
  j["interactions_success"] = s["interactions"];
  return j;
}

std::string HumanAblation(const ordered_json& r) {
  std::ostringstream o;
  const auto& d = r["design"];
  o << "ablation " << d["file"].get<std::string>() << ": test " << d["test"].get<std::string>()
    << " v reference " << d["reference"].get<std::string>() << ", " << r["cells"].size()
    << " cells";
  if (r.contains("drill")) {
    o << ", drill " << r["drill"].get<std::string>() << ", " << r["trials"].get<int>()
      << " trials a cell\n";
  } else {
    o << ", " << d["matches_per_cell"].get<int>() << " matches a cell of "
      << d["duration_s"].get<double>() << " s\n";
  }
  // "mean [lo, hi] unit" or "mean unit (n too small)", each number printed by `num`
  // after scaling by `scale`.
  auto ci = [](const ordered_json& x, const char* num, double scale = 1.0, const char* unit = "") {
    if (x.is_null() || x["mean"].is_null()) return std::string("n/a");
    const auto text = [&](double v) {
      char buf[32];
      std::snprintf(buf, sizeof buf, num, scale * v);
      return std::string(buf);
    };
    const std::string m = text(x["mean"].get<double>());
    if (x["ci95"].is_null()) return m + unit + " (" + kSmallNNote + ")";
    return m + " [" + text(x["ci95"][0].get<double>()) + ", " + text(x["ci95"][1].get<double>()) +
           "]" + unit;
  };
  auto levels = [](const ordered_json& l) {
    std::string s;
    for (const auto& [k, v] : l.items()) {
      s += (s.empty() ? "" : " ") + k + "=" + (v.is_string() ? v.get<std::string>() : v.dump());
    }
    return s;
  };
  for (const auto& c : r["cells"]) {
    char head[16];
    std::snprintf(head, sizeof head, "  cell %2d ", c["cell"].get<int>());
    o << head << levels(c["levels"]) << "\n      ";
    if (c.contains("goals_for")) {
      o << "goals/match for " << ci(c["goals_for"], "%.2f") << ", against "
        << ci(c["goals_against"], "%.2f") << ", difference " << ci(c["difference"], "%+.2f") << " ("
        << c["matches"].get<int>() << " matches";
      if (c.contains("missing") && c["missing"].get<int>() > 0) {
        o << ", " << c["missing"].get<int>() << " missing";
      }
      o << ")\n";
    } else {
      if (c.contains("time_to_posture_s")) {
        const auto& t = c["time_to_posture_s"];
        char buf[96];
        std::snprintf(buf, sizeof buf, "p50 %.2f s [%.2f, %.2f]  ", t["p50"].get<double>(),
                      t["p50_ci95"][0].get<double>(), t["p50_ci95"][1].get<double>());
        o << buf;
      }
      const auto& s = c["success_rate"];
      char buf[96];
      std::snprintf(buf, sizeof buf, "success %.1f %% [%.1f, %.1f]\n",
                    100.0 * s["rate"].get<double>(), 100.0 * s["ci95"][0].get<double>(),
                    100.0 * s["ci95"][1].get<double>());
      o << buf;
    }
  }
  auto text = [](const ordered_json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); };
  // Success is 0/1 per trial: its effects are printed in percentage points.
  auto effects = [&](const char* key, const char* what, const char* unit, double scale) {
    if (!r.contains(key)) return;
    o << what << "\n";
    for (const auto& e : r[key]) {
      o << "  " << e["factor"].get<std::string>() << " " << text(e["level"]) << " vs "
        << text(e["vs"]) << ": " << ci(e, "%+.3f", scale, unit) << "\n";
    }
  };
  auto interactions = [&](const char* key, const char* what, const char* unit, double scale) {
    if (!r.contains(key) || r[key].is_null() || r[key].empty()) return;
    o << what << "\n";
    for (const auto& e : r[key]) {
      o << "  " << e["factors"][0].get<std::string>() << " x " << e["factors"][1].get<std::string>()
        << " (" << text(e["levels"][0]) << ", " << text(e["levels"][1])
        << "): " << ci(e, "%+.3f", scale, unit) << "\n";
    }
  };
  effects("effects",
          "main effects on the goal difference (level vs first level, paired t 95 % CI):",
          " goals/match", 1.0);
  interactions("interactions", "two-factor interactions on the goal difference:", " goals/match",
               1.0);
  effects("effects_time_s", "main effects on the time to posture (paired t 95 % CI):", " s", 1.0);
  interactions("interactions_time_s", "two-factor interactions on the time to posture:", " s", 1.0);
  effects("effects_success", "main effects on the success rate (paired t 95 % CI):", " %", 100.0);
  interactions("interactions_success", "two-factor interactions on the success rate:", " %", 100.0);
  if (r.value("partial", false)) {
    o << "partial: " << r["missing"].get<int>()
      << " matches of the design are missing; effects use the matches every cell has\n";
  }
  if (r.contains("builds")) o << MixedBuildsText(r["builds"].get<std::vector<ordered_json>>());
  return o.str();
}

}  // namespace sb::bench
