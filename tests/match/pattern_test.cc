// Every shipped pattern file through the real loop: rendered frames with default
// imperfections -> vision -> ground truth from the simulator. Also at half the
// light with colours re-learned from 20 sample points per class, and the
// detector's hard cases (touching robots, a robot half out of its window).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "common/angle.h"
#include "common/rng.h"
#include "io/pattern_io.h"
#include "match/match.h"
#include "sim/camera/renderer.h"
#include "vision/color_learning.h"
#include "vision/pipeline.h"

namespace sb::match {
namespace {

const char* const kPatterns[] = {"default", "side_by_side", "circles", "stripes"};

RobotPattern Load(const std::string& name) {
  return io::LoadPattern(std::string(SB_SOURCE_DIR) + "/config/patterns/" + name + ".yaml");
}

// Vision against truth, frame by frame.
struct Accuracy : MatchObserver {
  double ball2 = 0, pos2 = 0, ang2 = 0;
  int ball_n = 0, ball_found = 0, robot_n = 0, robot_found = 0, swaps = 0, frames = 0;
  void OnFrame(const FrameInfo& f) override {
    if (!f.measured) return;
    ++frames;
    const WorldState& t = *f.truth;
    ++ball_n;
    if (f.ball_measured) {
      ++ball_found;
      const double e = Norm(*f.ball_measured - t.ball.pos);
      ball2 += e * e;
    }
    for (int i = 0; i < kNumRobots; ++i) {
      ++robot_n;
      if (!f.robots_measured[i]) continue;
      ++robot_found;
      const Pose2& m = *f.robots_measured[i];
      const Pose2& p = t.robots[i].pose;
      const double e = std::hypot(m.x - p.x, m.y - p.y);
      // A swap: the measurement sits on another robot rather than its own.
      for (int j = 0; j < kNumRobots; ++j) {
        if (j != i && std::hypot(m.x - t.robots[j].pose.x, m.y - t.robots[j].pose.y) < e) ++swaps;
      }
      const double a = WrapAngle(m.theta - p.theta);
      pos2 += e * e;
      ang2 += a * a;
    }
  }
  double BallRms() const { return 1e3 * std::sqrt(ball2 / std::max(1, ball_found)); }
  double RobotRms() const { return 1e3 * std::sqrt(pos2 / std::max(1, robot_found)); }
  double HeadingRms() const { return RadToDeg(std::sqrt(ang2 / std::max(1, robot_found))); }
};

MatchConfig PatternMatch(const RobotPattern& p) {
  MatchOptions o;
  o.mode = Mode::kVision;
  o.duration_s = 7.0;  // 200 frames of 35 ms
  o.patterns = {p, p};
  return BuildMatchConfig(o);
}

void ExpectTargets(const Accuracy& a, const std::string& what) {
  std::printf("%-24s ball %.3f mm, robots %.3f mm %.3f deg, found %.2f %% / %.2f %%, swaps %d\n",
              what.c_str(), a.BallRms(), a.RobotRms(), a.HeadingRms(),
              100.0 * a.ball_found / a.ball_n, 100.0 * a.robot_found / a.robot_n, a.swaps);
  EXPECT_GE(a.frames, 195) << what;
  EXPECT_LE(a.BallRms(), 2.0) << what;
  EXPECT_LE(a.RobotRms(), 3.0) << what;
  EXPECT_LE(a.HeadingRms(), 2.0) << what;
  EXPECT_EQ(a.swaps, 0) << what;
  EXPECT_GE(a.ball_found, 0.99 * a.ball_n) << what;
  EXPECT_GE(a.robot_found, 0.99 * a.robot_n) << what;
}

TEST(PatternMatch, EveryShippedPatternMeetsTheTargets) {
  for (const char* name : kPatterns) {
    const MatchConfig cfg = PatternMatch(Load(name));
    Accuracy a;
    RunMatch(cfg, 5, &a);
    ExpectTargets(a, name);
  }
  // Two teams, two patterns in one match.
  MatchOptions o;
  o.mode = Mode::kVision;
  o.duration_s = 7.0;
  o.patterns = {Load("circles"), Load("stripes")};
  Accuracy a;
  RunMatch(BuildMatchConfig(o), 6, &a);
  ExpectTargets(a, "circles v stripes");
}

// 20 sample pixels per class from the kickoff frame: points inside each class's
// shapes (inner 60 %), spread over the robots that carry it, and over the ball.
std::vector<vision::ClassSamples> Samples(const MatchConfig& cfg, const camera::Renderer& r,
                                          const WorldState& w) {
  Rng rng(17);
  std::map<std::string, std::vector<cv::Rect>> by;
  const auto add = [&](const std::string& cls, const Vec3& world) {
    const cv::Point2d px = r.Project(world);
    by[cls].push_back(
        cv::Rect(static_cast<int>(std::lround(px.x)), static_cast<int>(std::lround(px.y)), 1, 1));
  };
  for (int k = 0; k < 20; ++k) {
    // Uniform over the visible disc, shaded limb included, as a user clicking the ball.
    const double rr = 0.9 * cfg.sim.ball.radius_m * std::sqrt(Uniform(rng, 0, 1));
    const double a = Uniform(rng, -kPi, kPi);
    add(kBallClass,
        {w.ball.pos.x + rr * std::cos(a), w.ball.pos.y + rr * std::sin(a), cfg.sim.ball.radius_m});
  }
  std::map<std::string, std::vector<std::pair<int, PatternShape>>> shapes;
  for (int i = 0; i < kNumRobots; ++i) {
    const RobotId id = RobotAt(i);
    const RobotPattern& p = cfg.camera.patterns[static_cast<size_t>(id.team)];
    shapes[TeamName(id.team)].push_back({i, p.team});
    for (const PatternShape& s : p.ids[static_cast<size_t>(id.id)])
      shapes[s.color].push_back({i, s});
  }
  for (const auto& [cls, list] : shapes) {
    for (int k = 0; k < 20; ++k) {
      const auto& [i, s] = list[static_cast<size_t>(k) % list.size()];
      const Pose2& pose = w.robots[i].pose;
      const double u = 0.3 * s.length_m * Uniform(rng, -1, 1),
                   v = 0.3 * s.width_m * Uniform(rng, -1, 1);
      const double sr = std::sin(DegToRad(s.rotation_deg)), cr = std::cos(DegToRad(s.rotation_deg));
      const double lx = s.offset.x + cr * u - sr * v, ly = s.offset.y + sr * u + cr * v;
      const double c = std::cos(pose.theta), sn = std::sin(pose.theta);
      add(cls, {pose.x + c * lx - sn * ly, pose.y + sn * lx + c * ly,
                cfg.camera.patterns[0].robot_height_m});
    }
  }
  std::vector<vision::ClassSamples> out;
  for (auto& [cls, areas] : by) out.push_back({cls, areas});
  return out;
}

TEST(PatternMatch, HalfTheLightWithColoursLearnedFromTwentyPointsPerClass) {
  for (const char* name : kPatterns) {
    for (const vision::LearnedModel model :
         {vision::LearnedModel::kBox, vision::LearnedModel::kSamples}) {
      const std::string what =
          std::string(name) + (model == vision::LearnedModel::kBox ? " box" : " samples");
      MatchConfig cfg = PatternMatch(Load(name));
      cfg.camera.imperfections.light_gain = 0.5;
      camera::Renderer r(cfg.camera, 99);
      const WorldState w = InitialWorld(cfg);
      const camera::Frame f = r.Render(w);
      const vision::ColorLearning learned =
          vision::LearnColorClasses(f.bgr, Samples(cfg, r, w), vision::ColorClasses{}, model);
      for (const vision::LearnedClass& l : learned.learned) {
        EXPECT_EQ(l.pixels, 20) << what << " " << l.name;
        EXPECT_EQ(l.as_self, 20) << what << " " << l.name;
      }
      // The learned boxes, not the built-in ones, are what the loop then uses.
      for (const vision::LearnedClass& l : learned.learned) {
        const vision::NamedColorClass& k = *learned.classes.Get(l.name);
        EXPECT_NE(k, *vision::ColorClasses{}.Get(l.name)) << what << " " << l.name;
        if (model == vision::LearnedModel::kBox) {
          EXPECT_EQ(k.ranges.at(0), l.range);
        } else {
          EXPECT_TRUE(k.ranges.empty());
          EXPECT_GE(k.model.samples.size(), 5u) << what << " " << l.name;
        }
      }
      if (model == vision::LearnedModel::kBox) {
        Accuracy built_in;  // for the record: the built-in thresholds in the same light
        RunMatch(cfg, 5, &built_in);
        std::printf("%-24s built-in colours: ball %.3f mm, found %.2f %% / %.2f %%\n", name,
                    built_in.BallRms(), 100.0 * built_in.ball_found / built_in.ball_n,
                    100.0 * built_in.robot_found / built_in.robot_n);
      }
      cfg.vision.colors = learned.classes;
      Accuracy a;
      RunMatch(cfg, 5, &a);
      ExpectTargets(a, what + " at half light");
    }
  }
}

// Hard cases for the detector with each pattern, on clean rendered frames.
struct Bench {
  explicit Bench(const RobotPattern& p) : cfg(PatternMatch(p)) {
    cfg.camera.imperfections = {};
    cfg.camera.imperfections.noise_sigma = 0;
    cfg.camera.imperfections.flicker = 0;
    cfg.camera.imperfections.exposure_s = 0;
    renderer.emplace(cfg.camera, 1);
    std::vector<vision::PointPair> pts;
    for (const auto& q : camera::CalibrationTargets(*renderer))
      pts.push_back({q.u, q.v, q.x, q.y, q.z});
    calib = vision::Calibration::Fit(pts, vision::CalibModel::kCamera, {640, 480});
    pipeline.emplace(cfg.vision, *calib);
  }
  vision::Detections See(const std::vector<std::pair<int, Pose2>>& robots) {
    WorldState w = InitialWorld(cfg);
    for (RobotState& r : w.robots) r.active = false;
    w.ball.pos = {0.0, -0.5};
    for (const auto& [i, pose] : robots) {
      w.robots[i].active = true;
      w.robots[i].pose = pose;
      w.robots[i].twist = {};
    }
    return pipeline->Process(renderer->Render(w).bgr, 0.035 * frame++);
  }
  MatchConfig cfg;
  std::optional<camera::Renderer> renderer;
  std::optional<vision::Calibration> calib;
  std::optional<vision::VisionPipeline> pipeline;
  int frame = 0;
};

void ExpectAt(const vision::Detections& d, int i, const Pose2& p, const std::string& what) {
  ASSERT_TRUE(d.robots[i].found) << what << " robot " << i;
  EXPECT_LT(std::hypot(d.robots[i].pose.x - p.x, d.robots[i].pose.y - p.y), 0.003) << what;
  EXPECT_LT(std::abs(WrapAngle(d.robots[i].pose.theta - p.theta)), DegToRad(2)) << what;
}

TEST(PatternMatch, TouchingRobotsAndARobotHalfOutOfItsWindow) {
  for (const char* name : kPatterns) {
    Bench b(Load(name));
    // Side by side, nose to tail, face to face, team mates and opponents: 76 mm apart.
    const std::vector<std::pair<Pose2, Pose2>> layouts = {{{0, 0, kPi / 2}, {0.076, 0, kPi / 2}},
                                                          {{0, 0, 0}, {0.076, 0, 0}},
                                                          {{0, 0, 0}, {0.076, 0, kPi}},
                                                          {{0, 0, 0.3}, {0.06, 0.06, -2.0}}};
    for (const auto& [pa, pb] : layouts) {
      for (const auto& [i, j] : std::vector<std::pair<int, int>>{{0, 2}, {1, 4}}) {
        b.pipeline->Reset();
        const vision::Detections d = b.See({{i, pa}, {j, pb}});
        const std::string what =
            std::string(name) + " touching " + std::to_string(i) + "," + std::to_string(j);
        ExpectAt(d, i, pa, what);
        ExpectAt(d, j, pb, what);
        int found = 0;
        for (const auto& r : d.robots) found += r.found;
        EXPECT_EQ(found, 2) << what;  // no phantom robot from shapes of two robots
      }
    }
    // A robot that moved 10 cm since the last frame: its window (centred on the old
    // pose, ~11 cm half-size) holds only about half of it now.
    b.pipeline->Reset();
    const Pose2 p0{0.2, 0.1, 0.4}, p1{0.3, 0.1, 0.4};
    ExpectAt(b.See({{3, p0}}), 3, p0, std::string(name) + " before");
    const vision::Detections d = b.See({{3, p1}});
    ExpectAt(d, 3, p1, std::string(name) + " half out of its window");
    EXPECT_FALSE(d.robots[3].window.empty());
    // The robot's front edge lies beyond the window's right edge (image u is world x).
    EXPECT_LT(d.robots[3].window.br().x, b.renderer->Project({0.3375, 0.1, 0.075}).x);
  }
}

}  // namespace
}  // namespace sb::match
