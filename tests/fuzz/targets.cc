#include "tests/fuzz/targets.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "bench/bench.h"
#include "controller/motion.h"
#include "io/camera_io.h"
#include "io/files.h"
#include "io/record.h"
#include "io/scenario_io.h"
#include "io/vision_io.h"
#include "io/yaml_util.h"
#include "match/match.h"
#include "net/codec.h"
#include "sim/sim.h"
#include "vision/pipeline.h"

namespace sb::fuzz {
namespace {

std::string Text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Runs `body`; true when it accepted the input, false when it refused it as bad
// input. Anything else escapes.
template <typename F>
bool Refusable(F&& body) {
  try {
    body();
    return true;
  } catch (const io::ConfigError&) {
  } catch (const std::invalid_argument&) {
  }
  return false;
}

// A property every accepted input must keep, checked in release builds too.
void Require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz: property violated: %s\n", what);
    std::abort();
  }
}

bool Scenario(const std::uint8_t* d, std::size_t n) {
  return Refusable([&] {
    const match::Scenario s = io::ParseScenario(Text(d, n), "fuzz.yaml");
    // A loaded scenario must give a config the match accepts.
    const match::MatchConfig cfg = match::BuildMatchConfig(s.options);
    Require(cfg.options.duration_s > 0 && std::isfinite(cfg.options.duration_s), "duration");
  });
}

bool Camera(const std::uint8_t* d, std::size_t n) {
  return Refusable([&] {
    io::StrictMap m(io::LoadYamlString(Text(d, n), "fuzz.yaml"), "fuzz.yaml");
    match::CameraOverrides c;
    io::ReadCameraOverrides(m, &c);
  });
}

bool Colors(const std::uint8_t* d, std::size_t n) {
  return Refusable(
      [&] { io::ParseColorClassesFile(io::LoadYamlString(Text(d, n), "fuzz.yaml"), "fuzz.yaml"); });
}

bool Points(const std::uint8_t* d, std::size_t n) {
  return Refusable([&] {
    const io::PointFile pf =
        io::ParsePointFile(io::LoadYamlString(Text(d, n), "fuzz.yaml"), "fuzz.yaml");
    // What `calibrate` does next: every model is fitted or refused.
    for (const vision::CalibModel m :
         {vision::CalibModel::kBilinear, vision::CalibModel::kHomography,
          vision::CalibModel::kCamera}) {
      Refusable([&] {
        try {
          vision::Calibration::Fit(pf.points, m, pf.image_size.value_or(cv::Size(640, 480)));
        } catch (const cv::Exception&) {  // calibrate turns this into a refusal too
        }
      });
    }
  });
}

bool Calibration(const std::uint8_t* d, std::size_t n) {
  return Refusable([&] {
    const vision::Calibration c =
        io::ParseCalibration(io::LoadYamlString(Text(d, n), "fuzz.yaml"), "fuzz.yaml");
    // What `detect` does next: build the pipeline (its scale maps) from it.
    vision::VisionPipeline pipeline(vision::VisionConfig{}, c);
  });
}

bool Fll(const std::uint8_t* d, std::size_t n) {
  return Refusable([&] {
    const controller::RuleBase rules{Text(d, n), "'fuzz.fll'", n > 0 && d[0] == '['};
    const controller::MotionLimits limits;
    const auto c =
        controller::MakeMotionController(controller::ControllerKind::kFuzzy, limits, &rules);
    // Whatever the rules say, the wheels stay within their limits and finite.
    for (const Pose2 target : {Pose2{0.3, 0.2, 1.0}, Pose2{-0.5, 0.1, -2.5}, Pose2{0.01, 0, 3.1}}) {
      const WheelCommand w = c->Drive({0, 0, 0}, target);
      Require(std::isfinite(w.left_mps) && std::isfinite(w.right_mps), "finite wheels");
      Require(std::abs(w.left_mps) <= limits.max_wheel_speed_mps + 1e-9 &&
                  std::abs(w.right_mps) <= limits.max_wheel_speed_mps + 1e-9,
              "wheels within limits");
    }
  });
}

// A small image keeps each run fast: a 64 x 48 camera over the pitch (25 px/m).
vision::Calibration SmallCamera() {
  vision::CalibrationParams p;
  p.model = vision::CalibModel::kHomography;
  p.image_size = {64, 48};
  p.homography = {0.025, 0, -0.8, 0, -0.025, 0.6, 0, 0, 1};
  return vision::Calibration::FromParams(p);
}

bool Detect(const std::uint8_t* d, std::size_t n) {
  static const vision::Calibration calib = SmallCamera();
  return Refusable([&] {
    const cv::Mat img = io::DecodeCameraImage(Text(d, n), "fuzz.png", calib.image_size(),
                                              /*quiet=*/false);
    vision::VisionPipeline pipeline(vision::VisionConfig{}, calib);
    // Twice: the second frame searches the dynamic windows the first one set.
    for (int k = 0; k < 2; ++k) {
      const vision::Detections det = pipeline.Process(img, 0.035 * k);
      if (det.ball.found) {
        Require(std::isfinite(det.ball.world.x) && std::isfinite(det.ball.world.y), "ball finite");
      }
    }
  });
}

bool Jsonl(const std::uint8_t* d, std::size_t n) {
  return Refusable([&] {
    // What `merge` does: read the records, then check them as one run.
    const io::JsonlFile f = io::ParseJsonl(Text(d, n), "fuzz.jsonl");
    std::vector<bench::SourcedRecord> records;
    for (std::size_t k = 0; k < f.records.size(); ++k) {
      records.push_back({f.records[k], "fuzz.jsonl:" + std::to_string(f.lines[k])});
    }
    bench::CheckRecords(records, nullptr);
  });
}

// Every FIRASim / VSSReferee message serve and client decode. Decoders refuse
// by returning nothing, never by throwing; what they accept is finite, within
// the wheel limit and on the pitch.
bool Datagram(const std::uint8_t* d, std::size_t n) {
  const FieldGeometry field;
  constexpr double kMax = 1.2;
  bool any = false;
  if (const auto p = net::DecodePacket(d, n, kMax, field)) {
    any = true;
    for (const auto& w : p->wheels) {
      if (w) {
        Require(std::isfinite(w->left_mps) && std::isfinite(w->right_mps), "finite wheels");
        Require(std::fabs(w->left_mps) <= kMax && std::fabs(w->right_mps) <= kMax, "wheel limit");
      }
    }
    if (p->ball) Require(sim::InsidePitch(field, p->ball->pos), "replaced ball on the pitch");
    for (const auto& r : p->robots) {
      Require(sim::InsidePitch(field, {r.pose.x, r.pose.y}) && std::isfinite(r.pose.theta),
              "replaced robot on the pitch");
    }
  }
  if (const auto e = net::DecodeEnvironment(d, n)) {
    any = true;
    if (e->ball) Require(std::isfinite(e->ball->pos.x) && std::isfinite(e->ball->vel.y), "ball");
  }
  if (const auto c = net::DecodeRefereeCommand(d, n)) {
    any = true;
    Require(c->quadrant >= 0 && c->quadrant <= 4 && std::isfinite(c->timestamp_s), "referee");
  }
  if (const auto pl = net::DecodePlacement(d, n, field)) {
    any = true;
    for (const auto& r : pl->robots) {
      Require(r.id.id >= 0 && r.id.id < kRobotsPerTeam, "placement id");
    }
  }
  return any;
}

}  // namespace

const std::vector<Target>& Targets() {
  static const std::vector<Target> kTargets = {
      {"scenario", Scenario},       {"camera", Camera}, {"colors", Colors}, {"points", Points},
      {"calibration", Calibration}, {"fll", Fll},       {"detect", Detect}, {"jsonl", Jsonl},
      {"datagram", Datagram}};
  return kTargets;
}

const Target& TargetNamed(const std::string& name) {
  for (const Target& t : Targets()) {
    if (name == t.name) return t;
  }
  std::fprintf(stderr, "fuzz: no target %s\n", name.c_str());
  std::abort();
}

}  // namespace sb::fuzz
