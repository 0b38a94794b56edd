#include "io/record.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>

#include "io/files.h"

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

// Each input that defines a run changes the run object, so merge and resume can
// tell runs apart by it.
TEST(RecordTest, EveryRunInputChangesTheRunObject) {
  const json base = RunJson(MatchOptions{}, 1, 10, std::nullopt);
  const std::vector<std::pair<const char*, std::function<void(MatchOptions&)>>> edits = {
      {"duration_s", [](MatchOptions& o) { o.duration_s = 60; }},
      {"mode", [](MatchOptions& o) { o.mode = match::Mode::kTruth; }},
      {"home", [](MatchOptions& o) { o.yellow_controller = ControllerKind::kProportional; }},
      {"away", [](MatchOptions& o) { o.blue_controller = ControllerKind::kFuzzy; }},
      {"latency_ms", [](MatchOptions& o) { o.latency_ms = 70; }},
      {"period_ms", [](MatchOptions& o) { o.period_ms = 20; }},
      {"predictor", [](MatchOptions& o) { o.predictor = match::PredictorKind::kGh; }},
      {"calibration", [](MatchOptions& o) { o.calib_model = match::CalibModel::kBilinear; }},
      {"camera.noise_sigma", [](MatchOptions& o) { o.camera.noise_sigma = 4.0; }},
      {"camera.tilt_deg", [](MatchOptions& o) { o.camera.tilt_deg = 10.0; }},
      {"truth_noise.pos_sigma_m", [](MatchOptions& o) { o.truth_noise.pos_sigma_m = 0.004; }},
      {"referee.two_halves", [](MatchOptions& o) { o.two_halves = false; }},
      {"controllers.home.k_d", [](MatchOptions& o) { o.settings[0].gains.k_d = 1.0; }},
      {"controllers.away.k_a_turn", [](MatchOptions& o) { o.settings[1].gains.k_a_turn = 0.3; }},
      {"controllers.home.rules_hash",
       [](MatchOptions& o) {
         o.settings[0].rules = controller::RuleBase{"x", "'x'", false};
       }},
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
