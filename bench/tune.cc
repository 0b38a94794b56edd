#include "bench/tune.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <nlopt.hpp>

#include "bench/bench.h"
#include "bench/drill.h"
#include "bench/summary.h"
#include "common/rng.h"
#include "controller/motion.h"

namespace sb::bench {

std::vector<TuneParameter> TuneParameters(match::ControllerKind kind) {
  // Equal freedom: the task's arrival radius and the three gains for both laws, plus two
  // shape parameters each: the fuzzy partitions' side nodes, the proportional law's creep
  // floor (the shape of its translation term near the target). 6 and 6.
  const controller::MotionGains g;
  const controller::Arrival a;
  std::vector<TuneParameter> p = {{"arrival_radius_cm", 0.5, 5.0, a.radius_cm},
                                  {"k_d", 0.2, 4.0, g.k_d},
                                  {"k_a", 0.02, 1.0, g.k_a},
                                  {"k_a_turn", 0.02, 1.0, g.k_a_turn}};
  if (kind == match::ControllerKind::kFuzzy) {
    const controller::FuzzyShape s;
    p.push_back({"theta_r_side_deg", 30.0, 150.0, s.theta_r_side_deg});
    p.push_back({"theta_t_side_deg", 30.0, 150.0, s.theta_t_side_deg});
  } else {
    p.push_back({"creep_speed_cmps", 0.0, 20.0, g.creep_speed_cmps});
    p.push_back({"creep_gain_per_s", 0.0, 3.3, g.creep_gain_per_s});
  }
  return p;
}

match::ControllerSettings SettingsFromParameters(match::ControllerKind kind,
                                                 const std::vector<double>& x) {
  match::ControllerSettings s;
  s.arrival.radius_cm = x.at(0);
  s.gains.k_d = x.at(1);
  s.gains.k_a = x.at(2);
  s.gains.k_a_turn = x.at(3);
  if (kind == match::ControllerKind::kFuzzy) {
    // The Near step follows the arrival radius (FuzzyController); only the partitions move.
    controller::FuzzyShape shape;
    shape.theta_r_side_deg = x.at(4);
    shape.theta_t_side_deg = x.at(5);
    s.rules = controller::RuleBase{controller::ReshapeRuleBase(controller::EmbeddedFll(), shape),
                                   "'tuned fuzzy_shoot.fll'", false};
  } else {
    s.gains.creep_speed_cmps = x.at(4);
    s.gains.creep_gain_per_s = x.at(5);
  }
  return s;
}

double TuneObjectiveValue(const TuneOptions& t, const match::ControllerSettings& settings,
                          std::uint64_t seed, int trials) {
  const DrillEntry entry{"tuned", t.kind, settings};
  switch (t.objective) {
    case TuneObjective::kPosture: {
      PostureOptions d;
      d.plant = t.plant;
      d.trials = trials;
      d.jobs = t.jobs;
      d.seed = seed;
      d.entries = {entry};
      d.base = t.base;
      double sum = 0.0;
      const auto trials_run = RunPostureDrill(d);  // kept alive: the loop reads into it
      for (const PostureTrial& r : trials_run.at(0)) sum += r.time_s;
      return sum / trials;
    }
    case TuneObjective::kShoot: {
      DrillOptions d;
      d.mode = t.base.mode;
      d.trials = trials;
      d.jobs = t.jobs;
      d.seed = seed;
      d.base = t.base;
      d.entries = {entry};
      const DrillResult r = RunDrill(d).at(0);
      return 1.0 - static_cast<double>(r.goals) / r.trials;
    }
    case TuneObjective::kGoals: {
      // The tuned controller at home against the other controller with the paper's gains.
      BenchOptions b;
      b.match = t.base;
      b.match.yellow_controller = t.kind;
      b.match.settings[0] = settings;
      b.match.blue_controller = t.kind == match::ControllerKind::kFuzzy
                                    ? match::ControllerKind::kProportional
                                    : match::ControllerKind::kFuzzy;
      b.match.settings[1] = {};
      b.matches = trials;
      b.jobs = t.jobs;
      b.seed = seed;
      return -Summarize(RunBench(b)).difference.mean;
    }
  }
  throw std::invalid_argument("tune: unknown objective");
}

TuneResult RunTune(const TuneOptions& t, const TuneProgress& progress) {
  if (t.budget < 1) throw std::invalid_argument("tune: --budget must be >= 1");
  if (t.train_trials < 1 || t.test_trials < 1) throw std::invalid_argument("tune: trials >= 1");
  TuneResult res;
  res.parameters = TuneParameters(t.kind);
  const std::size_t n = res.parameters.size();
  std::vector<double> lo, hi, x;
  for (const TuneParameter& p : res.parameters) {
    lo.push_back(p.lo);
    hi.push_back(p.hi);
    x.push_back(p.start);
  }
  const std::uint64_t train_seed = Derive(t.seed, 0x747261696eull);
  const std::uint64_t test_seed = Derive(t.seed, 0x74657374ull);  // never seen in training
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_x = x;
  auto f = [&](const std::vector<double>& v) {
    const double y =
        TuneObjectiveValue(t, SettingsFromParameters(t.kind, v), train_seed, t.train_trials);
    ++res.evaluations;
    if (res.evaluations == 1) res.train_start = y;
    if (y < best) best = y, best_x = v;
    if (progress) progress(res.evaluations, y, best);
    return y;
  };
  nlopt::srand(t.seed);  // BOBYQA is deterministic; seeded in case NLopt draws anyway
  nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(n));
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_maxeval(t.budget);
  opt.set_xtol_rel(1e-4);
  std::vector<double> step;
  for (std::size_t i = 0; i < n; ++i) step.push_back(0.2 * (hi[i] - lo[i]));
  opt.set_initial_step(step);
  using Fn = decltype(f);
  opt.set_min_objective([](const std::vector<double>& v, std::vector<double>&,
                           void* data) { return (*static_cast<Fn*>(data))(v); },
                        &f);
  double fx = 0.0;
  try {
    const nlopt::result r = opt.optimize(x, fx);
    res.stop_reason = r == nlopt::MAXEVAL_REACHED ? "budget spent" : "converged";
  } catch (const nlopt::roundoff_limited&) {
    res.stop_reason = "roundoff limited";
  } catch (const std::runtime_error& e) {
    res.stop_reason = std::string("stopped: ") + e.what();
  }
  res.best = best_x;
  res.train_best = best;
  res.settings = SettingsFromParameters(t.kind, best_x);
  std::vector<double> start;
  for (const TuneParameter& p : res.parameters) start.push_back(p.start);
  res.test_start =
      TuneObjectiveValue(t, SettingsFromParameters(t.kind, start), test_seed, t.test_trials);
  res.test_best = TuneObjectiveValue(t, res.settings, test_seed, t.test_trials);
  return res;
}

}  // namespace sb::bench
