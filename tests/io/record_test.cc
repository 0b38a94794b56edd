#include "io/record.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <opencv2/core/utility.hpp>
#include <set>
#include <sstream>

#include "io/files.h"
#include "io/scenario_io.h"
#include "io/yaml_util.h"

namespace sb::io {
namespace {

using match::ControllerKind;
using match::MatchOptions;

Record Sample() {
  Record r;
  r.run = RunJson(MatchOptions{}, 7, 4, std::nullopt);
  match::MatchResult& m = r.result;
  m.index = 3;
  m.seed = 99;
  m.duration_s = 300.0;
  m.mode = match::Mode::kVision;
  m.swapped = true;
  m.half_kickoffs = {TeamColor::kBlue, TeamColor::kYellow};
  m.home.controller = ControllerKind::kFuzzy;
  m.away.controller = ControllerKind::kProportional;
  m.away.color = TeamColor::kBlue;
  m.home.goals = 3;
  m.home.shots = 9;
  m.home.shots_on_target = 4;
  m.home.time_to_first_shot_s = 1.25;
  m.frames = 8572;
  m.vision.ball_mm = {100, 0.8, 1.3, 2.5};
  m.predictor_mm = {90, 4.0, 9.0, 20.0};
  m.goals.push_back({35.618, TeamColor::kBlue, {-0.771, 0.098}});
  m.final_hash = 0xdeadbeefcafeull;
  m.timing = {4.8, 62.0, 0.05};
  return r;
}

TEST(RecordTest, RoundTripsThroughJson) {
  const Record r = Sample();
  const json j = ToJson(r);
  const Record back = RecordFromJson(j);
  EXPECT_EQ(ToJson(back).dump(), j.dump());
  EXPECT_EQ(back.result.half_kickoffs, r.result.half_kickoffs);
  EXPECT_EQ(back.result.mode, match::Mode::kVision);
  EXPECT_DOUBLE_EQ(back.result.duration_s, 300.0);
}

TEST(RecordTest, EveryWallClockFigureIsUnderTiming) {
  const json j = ToJson(Sample());
  for (const char* k : {"wall_s", "realtime_factor", "vision_ms_mean"}) {
    EXPECT_FALSE(j.contains(k)) << k;
    EXPECT_TRUE(j.at("timing").contains(k)) << k;
  }
  EXPECT_FALSE(ToJson(Sample(), /*timing=*/false).contains("timing"));
  EXPECT_EQ(j.at("half_kickoffs"), json({"blue", "yellow"}));
}

const std::string kEveryOption = std::string(SB_SOURCE_DIR) + "/tests/io/every_match_option.yaml";

// The options a config mapping sets, read as the config loaders read it.
MatchOptions ReadOptions(const YAML::Node& root) {
  StrictMap m(root, kEveryOption);
  MatchOptions o;
  ReadMatchOptions(m, &o);
  m.Finish();
  match::Validate(o);
  return o;
}

// Every key of a mapping by dotted path; the items of a list of mappings under the list's
// key, as the reader names them ("robots.pose").
void Keys(const YAML::Node& n, const std::string& prefix, std::set<std::string>* out) {
  if (n.IsMap()) {
    for (const auto& kv : n) {
      const std::string k = prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar();
      out->insert(k);
      Keys(kv.second, k, out);
    }
  } else if (n.IsSequence()) {
    for (const auto& e : n) Keys(e, prefix, out);
  }
}

// Every scalar value under n by its place ("robots[1].pose[2]"), in document order; the
// nodes are n's own, so assigning one edits n.
void Scalars(YAML::Node n, const std::string& at,
             std::vector<std::pair<std::string, YAML::Node>>* out) {
  if (n.IsMap()) {
    for (auto kv : n) Scalars(kv.second, (at.empty() ? "" : at + ".") + kv.first.Scalar(), out);
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      Scalars(n[i], at + "[" + std::to_string(i) + "]", out);
    }
  } else {
    out->emplace_back(at, n);
  }
}

// Values to try in place of `text`: the other bool, numbers nearby, or every name a choice
// key takes (the first that loads is used).
std::vector<std::string> OtherValues(const std::string& text) {
  if (text == "true") return {"false"};
  if (text == "false") return {"true"};
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  std::vector<std::string> out;
  if (!text.empty() && *end == '\0') {
    for (double d : {0.01, -0.01, 1.0, -1.0}) {
      std::ostringstream s;
      s << std::setprecision(12) << v + d;
      out.push_back(s.str());
    }
    return out;
  }
  const auto add = [&](const auto& table) {
    for (const auto& e : table) out.push_back(e.second);
  };
  add(ChoiceTable<match::Mode>::kNames);
  add(ChoiceTable<ControllerKind>::kNames);
  add(ChoiceTable<match::PredictorKind>::kNames);
  add(ChoiceTable<match::CalibModel>::kNames);
  add(ChoiceTable<TeamColor>::kNames);
  add(ChoiceTable<controller::ArrivalRule>::kNames);
  for (int i = 0; i < kNumRobots; ++i) out.push_back(RobotName(RobotAt(i)));
  out.insert(out.end(), {"kickoff", "placed"});
  out.erase(std::remove(out.begin(), out.end(), text), out.end());
  return out;
}

// Each value a config file sets is part of the run object, so merge and resume tell runs
// apart by it. A hand-kept list of fields misses the next one (it missed the placement and
// the sides), so the test follows the reader instead: the sample file must name exactly the
// keys ReadMatchOptions asks for (StrictMapKeyLog notes absent keys too, so a new key fails
// here until the file lists it), and then each value of the file is changed on its own: one
// that does not reach RunJson fails. Not covered: YAML read around StrictMap (its keys go
// unnoted) and options no config key sets (the next test).
TEST(RecordTest, EveryValueOfAConfigFileChangesTheRunObject) {
  const YAML::Node root = LoadYamlFile(kEveryOption);
  MatchOptions options;
  std::set<std::string> asked;
  {
    const StrictMapKeyLog log;
    options = ReadOptions(root);
    asked = log.keys();
  }
  std::set<std::string> in_file;
  Keys(root, "", &in_file);
  for (const std::string& k : asked) {
    EXPECT_TRUE(in_file.count(k)) << "the reader asks for " << k << ": add it to " << kEveryOption;
  }
  for (const std::string& k : in_file) {
    EXPECT_TRUE(asked.count(k)) << kEveryOption << " has " << k << ", which the reader ignores";
  }
  const json base = RunJson(options, 1, 10, std::nullopt);
  std::vector<std::pair<std::string, YAML::Node>> scalars;
  Scalars(root, "", &scalars);
  ASSERT_GT(scalars.size(), 80u);
  for (std::size_t k = 0; k < scalars.size(); ++k) {
    const auto& [at, node] = scalars[k];
    bool loaded = false;
    for (const std::string& other : OtherValues(node.Scalar())) {
      const YAML::Node edited = YAML::Clone(root);
      std::vector<std::pair<std::string, YAML::Node>> places;
      Scalars(edited, "", &places);
      places[k].second = other;
      MatchOptions o;
      try {
        o = ReadOptions(edited);
      } catch (const std::exception&) {
        continue;  // not a value this key takes
      }
      loaded = true;
      EXPECT_TRUE(FirstDifference(base, RunJson(o, 1, 10, std::nullopt)))
          << at << ": " << node.Scalar() << " -> " << other << " leaves the run object as it was";
      break;
    }
    EXPECT_TRUE(loaded) << at << ": no other value of " << node.Scalar()
                        << " loads; give OtherValues one";
  }
}

// The run's inputs that are not config keys: seed, match count, the config file's hash, and
// what --home-config / --pattern set.
TEST(RecordTest, EveryRunInputBesidesTheConfigChangesTheRunObject) {
  const json base = RunJson(MatchOptions{}, 1, 10, std::nullopt);
  const std::vector<std::pair<const char*, std::function<void(MatchOptions&)>>> edits = {
      {"controllers.home.k_d", [](MatchOptions& o) { o.settings[0].gains.k_d = 1.0; }},
      {"controllers.away.k_a_turn", [](MatchOptions& o) { o.settings[1].gains.k_a_turn = 0.3; }},
      {"controllers.home.rules_hash",
       [](MatchOptions& o) {
         o.settings[0].rules = controller::RuleBase{"x", "'x'", false};
       }},
      {"patterns.away.name", [](MatchOptions& o) { o.patterns[1].name = "other"; }},
      {"patterns.home.hash", [](MatchOptions& o) { o.patterns[0].robot_height_m = 0.08; }},
  };
  for (const auto& [name, edit] : edits) {
    MatchOptions o;
    edit(o);
    const auto d = FirstDifference(base, RunJson(o, 1, 10, std::nullopt), "run");
    ASSERT_TRUE(d.has_value()) << name;
    EXPECT_EQ(d->rfind(std::string("run.") + name + ":", 0), 0u) << *d;
  }
  EXPECT_TRUE(FirstDifference(base, RunJson(MatchOptions{}, 2, 10, std::nullopt)));
  EXPECT_TRUE(FirstDifference(base, RunJson(MatchOptions{}, 1, 12, std::nullopt)));
  EXPECT_TRUE(FirstDifference(base, RunJson(MatchOptions{}, 1, 10, 0x1234u)));
  EXPECT_FALSE(FirstDifference(base, RunJson(MatchOptions{}, 1, 10, std::nullopt)));
  EXPECT_EQ(base.at("version").get<std::string>(), ProgramVersion());
}

// What a shell command prints, trailing newline dropped ("" when it fails).
std::string Output(const std::string& command) {
  std::string out;
  if (std::FILE* p = popen(command.c_str(), "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    if (pclose(p) != 0) return "";
  }
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

// The run names the build and the CPU that made it, checked against independent readers:
// git for the commit, the OpenCV library for its version, /proc/cpuinfo for the features.
TEST(RecordTest, TheRunNamesItsBuildAndCpu) {
  const json run = RunJson(MatchOptions{}, 1, 10, std::nullopt);
  const json& b = run.at("build");
  const std::string src = std::filesystem::canonical(SB_SOURCE_DIR).string();
  const std::string top = Output("git -C '" + src + "' rev-parse --show-toplevel 2>/dev/null");
  const bool checkout = !top.empty() && std::filesystem::canonical(top).string() == src;
  if (checkout) {
    EXPECT_EQ(b.at("commit"), Output("git -C '" + src + "' rev-parse HEAD"))
        << "a build older than the checkout: rebuild";
    EXPECT_TRUE(b.at("dirty").is_boolean()) << b;
  } else {
    EXPECT_EQ(b.at("commit"), "unknown");
    EXPECT_TRUE(b.at("dirty").is_null()) << b;
  }
  const std::string flags = b.at("flags").get<std::string>();
  EXPECT_NE(flags.find("-ffp-contract=off"), std::string::npos) << flags;
  EXPECT_EQ((" " + flags).find(" -W"), std::string::npos) << "warning options: " << flags;
  EXPECT_FALSE(b.at("compiler").get<std::string>().empty());
  const json& lib = b.at("libraries");
  EXPECT_EQ(lib.at("opencv"), cv::getVersionString());
  for (const char* name : {"box2d", "fuzzylite", "protobuf", "eigen"}) {
    const std::string v = lib.at(name).get<std::string>();
    EXPECT_TRUE(!v.empty() &&
                std::all_of(v.begin(), v.end(),
                            [](unsigned char c) { return std::isdigit(c) || c == '.'; }))
        << name << ": " << v;
  }
  EXPECT_TRUE(lib.at("osmesa").is_null() || lib.at("osmesa").is_string()) << lib;
  // The CPU: every feature named, as the kernel lists it.
  const json& cpu = run.at("cpu");
  std::ifstream info("/proc/cpuinfo");
  std::string line, listed;
  while (std::getline(info, line)) {
    if (line.rfind("flags", 0) == 0) {
      listed = line.substr(line.find(':') + 1) + " ";
      break;
    }
  }
  if (cpu.at("arch") == "x86_64" && !listed.empty()) {
    const std::vector<std::pair<const char*, const char*>> names = {{"sse4.2", "sse4_2"},
                                                                    {"avx", "avx"},
                                                                    {"avx2", "avx2"},
                                                                    {"avx512f", "avx512f"},
                                                                    {"fma", "fma"}};
    for (const auto& [ours, kernel] : names) {
      EXPECT_EQ(cpu.at("features").at(ours).get<bool>(),
                listed.find(std::string(" ") + kernel + " ") != std::string::npos)
          << ours;
    }
  }
  // One binary on one machine: the same fingerprint every time; the run proper is the
  // run less exactly these two.
  EXPECT_EQ(RunJson(MatchOptions{}, 1, 10, std::nullopt), run);
  json less = run;
  less.erase("build");
  less.erase("cpu");
  EXPECT_EQ(RunProper(run), less);
  EXPECT_EQ(RunProper(less), less);
  EXPECT_EQ(run.size(), less.size() + 2);
}

// Sides and placement are in the run object only when not the defaults: the records of
// kickoff runs are as they were before it carried them.
TEST(RecordTest, KickoffRunsCarryNoSidesOrPlacement) {
  const json plain = RunJson(MatchOptions{}, 1, 10, std::nullopt);
  EXPECT_FALSE(plain.contains("yellow_defends_left"));
  EXPECT_FALSE(plain.contains("initial"));
  MatchOptions o;
  o.initial.kicking_team = TeamColor::kBlue;
  const json blue = RunJson(o, 1, 10, std::nullopt);
  EXPECT_EQ(blue.at("initial").dump(),
            R"({"kicking_team":"blue","explicit_robots":false,"robots":[],"ball":null})");
}

TEST(RecordTest, JsonlReaderKeepsCompleteLinesAndFlagsAKilledWritersTail) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "sb_record_test.jsonl").string();
  const std::string a = JsonlLine(Sample());
  Record r2 = Sample();
  r2.result.index = 1;
  const std::string b = JsonlLine(r2);
  {
    std::ofstream out(path, std::ios::binary);
    out << a << b << b.substr(0, b.size() / 2);
  }
  const JsonlFile f = ReadJsonl(path, /*allow_partial_tail=*/true);
  EXPECT_EQ(f.records.size(), 2u);
  EXPECT_TRUE(f.partial_tail);
  EXPECT_EQ(f.good_bytes, a.size() + b.size());
  EXPECT_EQ(f.lines, (std::vector<int>{1, 2}));
  try {
    ReadJsonl(path);
    FAIL() << "a half line must be an error for merge";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("sb_record_test.jsonl:3:"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(RecordTest, BadJsonlLineNamesFileAndLine) {
  const auto path = (std::filesystem::temp_directory_path() / "sb_bad.jsonl").string();
  WriteFileAtomic(path, JsonlLine(Sample()) + "{\"seed\": 1}\n");
  try {
    ReadJsonl(path);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":2:"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
  EXPECT_THROW(ReadJsonl("/nonexistent/x.jsonl"), ConfigError);
}

}  // namespace
}  // namespace sb::io
