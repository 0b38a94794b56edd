// End-to-end against the renderer's ground truth (needs the camera):
// - `match --record-raw` + `--log`, then `detect --video` on that video;
// - a names-only points file from a tilted, distorted frame, `calibrate`, `detect`.
#include <gtest/gtest.h>

#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "common/angle.h"
#include "common/landmarks.h"
#include "io/vision_io.h"
#include "tests/cli_fixture.h"
#include "tests/csv_table.h"

namespace sb {
namespace {

using sb::testing::Num;
using sb::testing::ReadCsv;
using VideoTruthTest = sb::clitest::CliFixture;

const char* const kRobots[] = {"yellow0", "yellow1", "yellow2", "blue0", "blue1", "blue2"};

double Rms(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return v.empty() ? NAN : std::sqrt(s / static_cast<double>(v.size()));
}

// A vision-mode match recorded losslessly, tracked again from the file: the
// figures of issue 15 (ball <= 2 mm RMS, robots <= 3 mm and <= 2 deg, 0 id swaps,
// found >= 99 %). SB_VIDEO_SECONDS shortens the match (default 60 s).
TEST_F(VideoTruthTest, DetectVideoOnARecordedMatchMatchesTheTruth) {
  const char* env = std::getenv("SB_VIDEO_SECONDS");
  const std::string seconds = env ? env : "60";
  std::string out, err;
  ASSERT_EQ(Run("match --mode vision --seed 3 --duration " + seconds + " --log " + P("truth.csv") +
                    " --record-raw " + P("raw.avi") + " --raw-codec huffyuv",
                &out, &err),
            0)
      << err;
  ASSERT_EQ(Run("render --points " + P("pts.yaml"), &out, &err), 0) << err;
  ASSERT_EQ(Run("calibrate --points " + P("pts.yaml") + " --model camera --out " + P("calib.yaml"),
                &out, &err),
            0)
      << err;
  ASSERT_EQ(Run("detect --video " + P("raw.avi") + " --calib " + P("calib.yaml") + " --csv " +
                    P("det.csv") + " --overlay " + P("overlay.avi"),
                &out, &err),
            0)
      << err;
  std::fprintf(stderr, "%s", err.c_str());  // the summary line, with tracking frames/s
  const auto truth = ReadCsv(P("truth.csv"));
  const auto det = ReadCsv(P("det.csv"));
  ASSERT_GT(truth.size(), 100u);
  ASSERT_EQ(det.size(), truth.size()) << "one video frame per control frame";

  std::vector<double> ball_mm, robot_mm, heading_deg;
  int ball_found = 0, robots_seen = 0, robots_found = 0, swaps = 0, unlike_live = 0;
  for (std::size_t k = 0; k < det.size(); ++k) {
    const auto& d = det[k];
    const auto& t = truth[k];
    ASSERT_EQ(std::stoul(d.at("frame")), k);
    // The lossless video through the same tracking gives the live loop's ball (the
    // log's meas_x/meas_y, printed to 1 um).
    if ((d.at("ball_found") == "1") != !t.at("meas_x").empty() ||
        (!t.at("meas_x").empty() && (std::abs(Num(d, "ball_x") - Num(t, "meas_x")) > 1.5e-6 ||
                                     std::abs(Num(d, "ball_y") - Num(t, "meas_y")) > 1.5e-6))) {
      ++unlike_live;
    }
    if (d.at("ball_found") == "1") {
      ++ball_found;
      ball_mm.push_back(1e3 * std::hypot(Num(d, "ball_x") - Num(t, "ball_x"),
                                         Num(d, "ball_y") - Num(t, "ball_y")));
    }
    for (const char* n : kRobots) {
      const std::string r(n);
      if (t.at(r + "_x").empty()) continue;  // not on the pitch
      ++robots_seen;
      if (d.at(r + "_found") != "1") continue;
      ++robots_found;
      const double x = Num(d, r + "_x"), y = Num(d, r + "_y");
      robot_mm.push_back(1e3 * std::hypot(x - Num(t, r + "_x"), y - Num(t, r + "_y")));
      heading_deg.push_back(RadToDeg(WrapAngle(Num(d, r + "_theta") - Num(t, r + "_theta"))));
      // An id swap: the detection sits nearer another robot's true centre.
      double own = 1e9, other = 1e9;
      for (const char* m : kRobots) {
        const std::string s(m);
        if (t.at(s + "_x").empty()) continue;
        const double dist = std::hypot(x - Num(t, s + "_x"), y - Num(t, s + "_y"));
        (s == r ? own : other) = std::min(s == r ? own : other, dist);
      }
      if (other < own) ++swaps;
    }
  }
  const double n = static_cast<double>(det.size());
  std::fprintf(stderr,
               "%zu frames: ball found %.2f %% RMS %.3f mm; robots found %.2f %% RMS %.3f mm, "
               "heading RMS %.3f deg; %d id swaps\n",
               det.size(), 100.0 * ball_found / n, Rms(ball_mm), 100.0 * robots_found / robots_seen,
               Rms(robot_mm), Rms(heading_deg), swaps);
  EXPECT_GE(ball_found, 0.99 * n);
  EXPECT_GE(robots_found, 0.99 * robots_seen);
  EXPECT_LE(Rms(ball_mm), 2.0);
  EXPECT_LE(Rms(robot_mm), 3.0);
  EXPECT_LE(Rms(heading_deg), 2.0);
  EXPECT_EQ(swaps, 0);
  EXPECT_EQ(unlike_live, 0) << "frames whose ball differs from the live match's";

  cv::VideoCapture overlay(P("overlay.avi"), cv::CAP_FFMPEG);
  ASSERT_TRUE(overlay.isOpened());
  int frames = 0;
  for (cv::Mat f; overlay.read(f);) ++frames;
  EXPECT_EQ(frames, static_cast<int>(det.size()));
}

// A names-only points file from a frame of a tilted, distorted camera (the pixels
// of the landmarks plus 0.3 px of click noise), `calibrate`, then `detect` on the
// frame: within a few mm of the truth. Also the shipped example of
// docs/notes/calibrate_real_frame.md, so the page stays true.
TEST_F(VideoTruthTest, NamedLandmarksCalibrateATiltedDistortedCamera) {
  const std::string examples = std::string(SB_SOURCE_DIR) + "/config/examples/";
  std::string out, err;
  ASSERT_EQ(Run("render --camera " + examples + "tilted_camera.yaml --seed 5 --time 4 --out " +
                    P("frame.png") + " --truth " + P("truth.json") + " --points " + P("exact.yaml"),
                &out, &err),
            0)
      << err;
  const nlohmann::json truth = nlohmann::json::parse(Slurp(P("truth.json")));

  // Name every target by its world point; drop the coordinates.
  const std::vector<NamedLandmark> table = FieldLandmarks(FieldGeometry{});
  std::mt19937 rng(7);
  std::normal_distribution<double> click(0.0, 0.3);
  std::string names = "points:\n";
  int named = 0;
  for (const vision::PointPair& p : io::LoadPointFile(P("exact.yaml")).points) {
    const NamedLandmark* hit = nullptr;
    for (const NamedLandmark& l : table) {
      if (std::abs(l.point.x - p.x) + std::abs(l.point.y - p.y) + std::abs(l.point.z - p.z) < 1e-5)
        hit = &l;
    }
    ASSERT_NE(hit, nullptr) << p.x << " " << p.y << " " << p.z;
    char line[128];
    std::snprintf(line, sizeof line, "  - {name: %s, u: %.2f, v: %.2f}\n", hit->name.c_str(),
                  p.u + click(rng), p.v + click(rng));
    names += line;
    ++named;
  }
  EXPECT_EQ(named, 47);
  Write("named.yaml", names);

  for (const std::string& points : {P("named.yaml"), examples + "tilted_points.yaml"}) {
    SCOPED_TRACE(points);
    const std::string calib = P("calib.yaml");
    std::filesystem::remove(calib);
    ASSERT_EQ(Run("calibrate --points " + points + " --model camera --out " + calib, &out, &err), 0)
        << err;
    double residual_mm = 1e9;
    const auto at = out.find("residual RMS ");
    ASSERT_NE(at, std::string::npos) << out;
    residual_mm = std::stod(out.substr(at + 13));
    std::fprintf(stderr, "%s", out.c_str());
    EXPECT_LT(residual_mm, 2.0);
    ASSERT_EQ(Run("detect --calib " + calib + " --json " + P("frame.png"), &out, &err), 0) << err;
    const nlohmann::json det = nlohmann::json::parse(out).at(0);
    ASSERT_FALSE(det["ball"].is_null());
    const double ball_mm =
        1e3 * std::hypot(det["ball"]["x"].get<double>() - truth["ball"]["x"].get<double>(),
                         det["ball"]["y"].get<double>() - truth["ball"]["y"].get<double>());
    EXPECT_LT(ball_mm, 3.0);
    int active = 0;
    for (const auto& t : truth["robots"]) active += t["active"].get<bool>() ? 1 : 0;
    ASSERT_EQ(det["robots"].size(), static_cast<std::size_t>(active));
    double worst_mm = 0, worst_deg = 0;
    for (const auto& r : det["robots"]) {
      for (const auto& t : truth["robots"]) {
        if (t["team"] != r["team"] || t["id"] != r["id"]) continue;
        worst_mm =
            std::max(worst_mm, 1e3 * std::hypot(r["x"].get<double>() - t["x"].get<double>(),
                                                r["y"].get<double>() - t["y"].get<double>()));
        worst_deg = std::max(
            worst_deg,
            std::abs(RadToDeg(WrapAngle(r["theta"].get<double>() - t["theta"].get<double>()))));
      }
    }
    std::fprintf(stderr, "  ball off by %.2f mm, robots by at most %.2f mm and %.2f deg\n", ball_mm,
                 worst_mm, worst_deg);
    EXPECT_LT(worst_mm, 4.0);
    // The worst of six robots in one frame (the RMS over a match is bounded at 2 deg above).
    EXPECT_LT(worst_deg, 2.5);
  }
}

// Every file of config/examples/ (the README's "Example files") does what the README says
// with the command it shows: a file added there without a use here fails the test.
TEST_F(VideoTruthTest, EveryExampleFileWorksWithItsReadmeCommand) {
  const std::string dir = std::string(SB_SOURCE_DIR) + "/config/examples/";
  std::string out, err;
  std::vector<std::string> used;
  auto record = [&](const std::string& file, const std::string& args) {
    used.push_back(file);
    EXPECT_EQ(Run(args, &out, &err), 0) << file << ": " << err;
    return args.find("--json") == std::string::npos ? nlohmann::json() : nlohmann::json::parse(out);
  };
  // A match config: its seed, mode and duration reach the run identity.
  nlohmann::json r =
      record("match.yaml", "match --config " + dir + "match.yaml --duration 5 --json");
  EXPECT_EQ(r["run"]["base_seed"], 7);
  EXPECT_EQ(r["run"]["mode"], "vision");
  // A controller file: its gains are the home team's.
  r = record("controller.yaml",
             "match --mode truth --duration 2 --json --home-config " + dir + "controller.yaml");
  EXPECT_NE(r["run"].dump().find("\"creep_speed_cmps\":3.0"), std::string::npos) << r["run"];
  // A team's own pattern: rendered and read back within a millimetre.
  r = record("ours.yaml", "match --duration 5 --json --pattern " + dir + "ours.yaml");
  EXPECT_LT(r["vision"]["robot_rmse_mm"].get<double>(), 1.0);
  EXPECT_EQ(r["vision"]["robot_n"].get<int>(), 6 * r["frames"].get<int>());
  // Colour samples on the seed-1 kickoff frame: every class learned and given back.
  ASSERT_EQ(Run("render --seed 1 --time 0 --out " + P("kickoff.png"), &out, &err), 0) << err;
  record("samples.yaml", "colors --image " + P("kickoff.png") + " --samples " + dir +
                             "samples.yaml --out " + P("colors.yaml"));
  int classes = 0;
  std::istringstream lines(out);
  for (std::string l; std::getline(lines, l);) {
    const auto at = l.find(" % as itself");
    if (at == std::string::npos) continue;
    ++classes;
    EXPECT_GE(std::stod(l.substr(l.rfind(' ', at - 1) + 1)), 95.0) << l;
  }
  EXPECT_EQ(classes, 6) << out;
  // The tilted camera and its landmark pixels: NamedLandmarksCalibrateATiltedDistortedCamera.
  used.push_back("tilted_camera.yaml");
  used.push_back("tilted_points.yaml");
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    EXPECT_NE(std::find(used.begin(), used.end(), name), used.end())
        << "config/examples/" << name << " has no use in this test";
  }
}

// Recording 2 s of a vision match: the record is the one without the video (apart
// from timing) and the vision renders only its windows outside those 2 s; detect
// --video refuses the overlay video and takes the raw record of the same match.
TEST_F(VideoTruthTest, RecordKeepsTheMatchAndDetectRefusesTheOverlayVideo) {
  std::string plain, out, err;
  ASSERT_EQ(Run("match --mode vision --seed 2 --duration 6 --json", &plain, &err), 0) << err;
  ASSERT_EQ(Run("match --mode vision --seed 2 --duration 6 --json --record " + P("o.avi") +
                    " --record-range 2:4 --record-raw " + P("raw.avi") + " --raw-codec huffyuv",
                &out, &err),
            0)
      << err;
  nlohmann::json a = nlohmann::json::parse(plain), b = nlohmann::json::parse(out);
  const double windowed = b["timing"]["windowed_rate"], alone = a["timing"]["windowed_rate"];
  a.erase("timing");
  b.erase("timing");
  EXPECT_EQ(a, b);
  // --record-raw wants every frame in full; --record alone only its 2 s of 6.
  EXPECT_EQ(windowed, 0.0);
  ASSERT_EQ(Run("match --mode vision --seed 2 --duration 6 --json --record " + P("o.avi") +
                    " --record-range 2:4",
                &out, &err),
            0)
      << err;
  const double recorded = nlohmann::json::parse(out)["timing"]["windowed_rate"];
  EXPECT_GT(recorded, 0.5) << "windowed rendering stays on outside the recorded range";
  EXPECT_LE(recorded, alone - 0.3) << "and is off inside it";
  ASSERT_EQ(Run("render --points " + P("pts.yaml"), &out, &err), 0) << err;
  ASSERT_EQ(Run("calibrate --points " + P("pts.yaml") + " --model camera --out " + P("calib.yaml"),
                &out, &err),
            0)
      << err;
  EXPECT_EQ(
      Run("detect --video " + P("o.avi") + " --calib " + P("calib.yaml") + " --csv " + P("o.csv"),
          &out, &err),
      2);
  EXPECT_NE(err.find("this is an overlay video (match --record): record with `--record-raw`"),
            std::string::npos)
      << err;
  EXPECT_FALSE(std::filesystem::exists(P("o.csv")));
  ASSERT_EQ(Run("detect --video " + P("raw.avi") + " --calib " + P("calib.yaml") + " --csv " +
                    P("raw.csv"),
                &out, &err),
            0)
      << err;
  EXPECT_EQ(ReadCsv(P("raw.csv")).size(), 6000u / 35u + 1u);
}

}  // namespace
}  // namespace sb
