// `soccerbench render`: one camera frame of a kickoff or a scenario's start
// (optionally after S seconds of the real match loop), plus ground truth and
// calibration points.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "common/rng.h"
#include "io/camera_io.h"
#include "io/files.h"
#include "io/scenario_io.h"
#include "io/yaml_util.h"
#include "match/match.h"
#include "match/runner.h"
#include "sim/sim.h"
#include "tools/commands.h"
#include "tools/pattern_args.h"

#ifdef SB_WITH_OSMESA
#include "codec/codec.h"
#include "sim/camera/renderer.h"
#endif

namespace sb::tools {
namespace {

struct RenderOptions {
  std::optional<std::uint64_t> seed;
  std::string out;
  std::string scenario;
  double time_s = 0.0;
  std::string truth;
  std::string camera;
  std::string points;
  PatternArgs patterns;
};

#ifdef SB_WITH_OSMESA

std::string Fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

nlohmann::json Truth(const WorldState& s, const camera::Renderer& r, const camera::Frame& f) {
  nlohmann::json j;
  j["tick"] = s.tick;
  j["time_s"] = TickToSeconds(s.tick);
  j["capture_tick"] = f.capture_tick;
  const double rad = r.config().ball.radius_m;
  const cv::Point2d b = r.Project({s.ball.pos.x, s.ball.pos.y, rad});
  j["ball"] = {{"x", s.ball.pos.x},  {"y", s.ball.pos.y}, {"vx", s.ball.vel.x},
               {"vy", s.ball.vel.y}, {"u", b.x},          {"v", b.y}};
  j["robots"] = nlohmann::json::array();
  for (int i = 0; i < kNumRobots; ++i) {
    const RobotState& rs = s.robots[i];
    const RobotId id = RobotAt(i);
    nlohmann::json rj = {{"team", TeamName(id.team)},
                         {"id", id.id},
                         {"active", rs.active},
                         {"x", rs.pose.x},
                         {"y", rs.pose.y},
                         {"theta", rs.pose.theta}};
    // Pixel of the top centre (7.5 cm up), where the patches are.
    const cv::Point2d p = r.Project({rs.pose.x, rs.pose.y, r.config().robot.size_m});
    rj["u"] = p.x;
    rj["v"] = p.y;
    j["robots"].push_back(rj);
  }
  j["score"] = {{"yellow", s.score.yellow}, {"blue", s.score.blue}};
  return j;
}

std::string PointsYaml(const std::vector<camera::CalibrationPoint>& pts) {
  // Calibration targets: pixel (u, v) <-> world (x, y, z) in metres.
  std::ostringstream o;
  o << "# soccerbench render --points: exact pixels of field landmarks (metres, pixels)\n";
  o << "points:\n";
  for (const camera::CalibrationPoint& p : pts) {
    o << "  - {u: " << Fixed(p.u, 6) << ", v: " << Fixed(p.v, 6) << ", x: " << Fixed(p.x, 6)
      << ", y: " << Fixed(p.y, 6) << ", z: " << Fixed(p.z, 6) << "}\n";
  }
  return o.str();
}

// Keeps the ground truth of the last control frame.
class LastTruth : public match::MatchObserver {
 public:
  void OnFrame(const match::FrameInfo& info) override {
    if (info.truth != nullptr) state = *info.truth;
  }
  WorldState state;
};

int RunRender(const RenderOptions& o) {
  if (!std::isfinite(o.time_s) || o.time_s < 0.0) {
    throw std::invalid_argument("--time must be a non-negative number of seconds");
  }
  if (o.out.empty() && o.points.empty()) {
    throw std::invalid_argument("render: give --out FRAME.png and/or --points POINTS.yaml");
  }
  // Every output is checked before the (possibly long) run to the frame.
  std::vector<std::string> inputs = {o.scenario, o.camera};
  for (const std::string& f : PatternInputs(o.patterns)) inputs.push_back(f);
  io::CheckOutputPath("--out", o.out, inputs, /*image=*/true);
  io::CheckOutputPath("--truth", o.truth, inputs);
  io::CheckOutputPath("--points", o.points, inputs);
  io::CheckDistinctOutputs({{"--out", o.out}, {"--truth", o.truth}, {"--points", o.points}});
  // The camera file over the scenario's camera: block, key by key (read before the run).
  const match::CameraOverrides file_camera =
      o.camera.empty() ? match::CameraOverrides{} : io::LoadCameraFile(o.camera);
  std::uint64_t seed = o.seed.value_or(1);
  match::MatchOptions options;
  if (!o.scenario.empty()) {
    const match::Scenario sc = io::LoadScenario(o.scenario);
    options = sc.options;
    if (!o.seed) seed = sc.seed;
  }
  // The scene comes from the real loop (truth mode: no frames rendered on the way).
  options.mode = match::Mode::kTruth;
  options.patterns = ApplyPatternOptions(o.patterns, options.patterns);
  match::MatchConfig config =
      WithPatternFiles(o.patterns, [&] { return match::BuildMatchConfig(options); });
  // A frame of the match: not after its end (a 0:10 s scenario has no frame at 20 s).
  if (o.time_s > options.duration_s) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "--time %g: beyond the match (%g s%s)", o.time_s,
                  options.duration_s, o.scenario.empty() ? "" : ", the scenario's duration_s");
    throw std::invalid_argument(buf);
  }
  WorldState state = match::InitialWorld(config);
  if (o.time_s > 0) {
    // The full-length match (its referee timing is the match's), stepped up to S.
    LastTruth last;
    match::MatchRunner runner(config, seed, &last);
    const auto end = static_cast<std::int64_t>(std::llround(o.time_s * 1000.0));
    while (!runner.done() && runner.world().tick < end) {
      runner.Sense();
      runner.Advance();
    }
    state = last.state;
  }

  camera::CameraConfig cam = config.camera;
  match::ApplyCameraOverrides(file_camera, &cam);
  try {
    cam.Validate();  // each alone was checked; together (e.g. k1 with another fov) may not be
  } catch (const std::invalid_argument& e) {
    throw io::ConfigError("--camera " + o.camera + " over the scenario's camera: " + e.what());
  }
  if (cam.imperfections.drop_rate > 0) {
    std::cerr << "soccerbench render: ignoring the camera's drop_rate for a single frame\n";
    cam.imperfections.drop_rate = 0;
  }

  // Same camera stream as the match, so the frame equals the match's frame at that tick.
  camera::Renderer renderer(cam, Derive(seed, match::kCameraSeedStream));
  if (!o.points.empty()) io::WriteFileAtomic(o.points, PointsYaml(CalibrationTargets(renderer)));
  if (o.out.empty()) return 0;
  const camera::Frame frame = renderer.Render(state);
  const std::string tmp = io::TempPathFor(o.out);
  if (!codec::WriteImage(tmp, frame.bgr)) {
    std::remove(tmp.c_str());
    throw io::ConfigError(o.out + ": cannot write the image (unknown extension or directory?)");
  }
  io::CommitTemp(tmp, o.out);
  if (!o.truth.empty()) {
    io::WriteFileAtomic(o.truth, Truth(state, renderer, frame).dump(2) + "\n");
  }
  std::printf("wrote %s (tick %lld, %dx%d)\n", o.out.c_str(),
              static_cast<long long>(frame.capture_tick), frame.bgr.cols, frame.bgr.rows);
  return 0;
}

#else

int RunRender(const RenderOptions&) {
  throw std::runtime_error("render: this build has no camera (configure with -DSB_WITH_OSMESA=ON)");
}

#endif

}  // namespace

void AddRenderCommand(CLI::App& app, Handler* run) {
  auto opts = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Render one overhead camera frame (PNG) of a kickoff, a scenario or S s of play");
  cmd->add_option("--seed", opts->seed,
                  "Random seed: camera noise and the match (default 1, or the scenario's)")
      ->check(SeedCheck());
  cmd->add_option("--out", opts->out, "Output image (PNG)");
  cmd->add_option("--scenario", opts->scenario, "Start from this scenario file's placement");
  cmd->add_option("--time", opts->time_s,
                  "Seconds of the match loop (truth mode) before the frame (default 0)")
      ->check(Within(0.0, 86400.0));
  cmd->add_option("--truth", opts->truth, "Write ground truth (poses and pixels) as JSON");
  cmd->add_option("--camera", opts->camera, "Camera config YAML (see docs/notes/camera.md)");
  cmd->add_option("--points", opts->points,
                  "Write calibration targets: points: [{u, v, x, y, z}, ...] (pixels, metres)");
  AddPatternOptions(cmd, &opts->patterns);
  cmd->callback([opts, run] { *run = [opts] { return RunRender(*opts); }; });
}

}  // namespace sb::tools
