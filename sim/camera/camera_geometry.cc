#include "sim/camera/camera_geometry.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "common/angle.h"
#include "common/landmarks.h"

namespace sb::camera {
namespace internal {
namespace {

using Mat3 = std::array<std::array<double, 3>, 3>;

Mat3 Mul(const Mat3& a, const Mat3& b) {
  Mat3 m{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      m[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
    }
  }
  return m;
}

Mat3 RotX(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
}

Mat3 RotZ(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
}

}  // namespace

CameraGeometry CameraGeometry::From(const CameraModel& model) {
  CameraGeometry g;
  // R0: camera x = world +x, camera y (image down) = world -y, optical axis = world -z.
  const Mat3 r0{{{1, 0, 0}, {0, -1, 0}, {0, 0, -1}}};
  g.r = Mul(Mul(Mul(RotZ(DegToRad(model.yaw_deg)), RotX(DegToRad(model.tilt_deg))), r0),
            RotZ(DegToRad(model.roll_deg)));
  g.c = model.position;
  g.width = model.width_px;
  g.height = model.height_px;
  g.f = 0.5 * model.height_px / std::tan(0.5 * DegToRad(model.fov_y_deg));
  g.cx = 0.5 * model.width_px - 0.5;  // pixel centres at integers
  g.cy = 0.5 * model.height_px - 0.5;
  g.k1 = model.k1;
  g.k2 = model.k2;
  return g;
}

Vec3 CameraGeometry::ToCamera(const Vec3& w) const {
  const double dx = w.x - c.x, dy = w.y - c.y, dz = w.z - c.z;
  // R^T (w - c): rows of R^T are the columns of R.
  return {r[0][0] * dx + r[1][0] * dy + r[2][0] * dz, r[0][1] * dx + r[1][1] * dy + r[2][1] * dz,
          r[0][2] * dx + r[1][2] * dy + r[2][2] * dz};
}

Vec3 CameraGeometry::DirToWorld(const Vec3& d) const {
  return {r[0][0] * d.x + r[0][1] * d.y + r[0][2] * d.z,
          r[1][0] * d.x + r[1][1] * d.y + r[1][2] * d.z,
          r[2][0] * d.x + r[2][1] * d.y + r[2][2] * d.z};
}

cv::Point2d CameraGeometry::NormToPixel(double x, double y) const {
  const double s = Factor(x * x + y * y);
  return {f * x * s + cx, f * y * s + cy};
}

cv::Point2d CameraGeometry::PixelToNorm(double u, double v) const {
  const double xd = (u - cx) / f, yd = (v - cy) / f;
  if (!distorted()) return {xd, yd};
  const double rd = std::hypot(xd, yd);
  if (rd == 0.0) return {0.0, 0.0};
  const double r = UndistortRadius(rd, k1, k2);
  const double s = r / rd;
  return {xd * s, yd * s};
}

namespace {

double Distort(double r, double k1, double k2) {
  const double r2 = r * r;
  return r * (1.0 + k1 * r2 + k2 * r2 * r2);
}

double DistortSlope(double r, double k1, double k2) {
  const double r2 = r * r;
  return 1.0 + 3.0 * k1 * r2 + 5.0 * k2 * r2 * r2;
}

}  // namespace

double UndistortRadius(double rd, double k1, double k2) {
  if (rd <= 0.0) return 0.0;
  // Bracket the root, then safeguarded Newton. Monotonicity over the image is
  // checked once by DistortionMonotonic (Validate), not here.
  double lo = 0.0, hi = rd;
  for (int i = 0; Distort(hi, k1, k2) < rd; ++i) {
    if (i == 60 || DistortSlope(hi, k1, k2) <= 0.0) return -1.0;
    lo = hi;
    hi *= 1.5;
  }
  double r = rd;
  if (!(r > lo && r < hi)) r = 0.5 * (lo + hi);
  for (int it = 0; it < 100; ++it) {
    const double g = Distort(r, k1, k2) - rd;
    if (g > 0) {
      hi = r;
    } else {
      lo = r;
    }
    double next = r - g / DistortSlope(r, k1, k2);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool done = std::abs(next - r) <= 1e-15 * r;
    r = next;
    if (done) break;
  }
  return r;
}

bool DistortionMonotonic(double rd_max, double k1, double k2) {
  // Walk out in small steps: the slope must stay positive until the image
  // corner's distorted radius is reached.
  const int kSteps = 4096;
  const double step = 4.0 * rd_max / kSteps;
  for (int i = 1; i <= kSteps; ++i) {
    const double r = step * i;
    if (DistortSlope(r, k1, k2) <= 0.0) return false;
    if (Distort(r, k1, k2) >= rd_max) return true;
  }
  return false;
}

}  // namespace internal

namespace {

void Check(bool ok, const std::string& field, const std::string& message) {
  if (!ok) throw std::invalid_argument("camera config: " + field + ": " + message);
}

bool Finite(double v) { return std::isfinite(v); }

}  // namespace

void CameraConfig::Validate() const {
  const CameraModel& m = model;
  Check(m.width_px > 0 && m.width_px <= 8192, "model.width_px", "must be in [1, 8192]");
  Check(m.height_px > 0 && m.height_px <= 8192, "model.height_px", "must be in [1, 8192]");
  Check(Finite(m.position.x) && Finite(m.position.y) && Finite(m.position.z), "model.position",
        "must be finite");
  Check(m.position.z > std::max({field.wall_height_m, robot.size_m, 2.0 * ball.radius_m}) + 0.1,
        "model.position.z", "must be at least 0.1 m above the walls, robots and ball");
  Check(Finite(m.tilt_deg) && std::abs(m.tilt_deg) < 75.0, "model.tilt_deg",
        "must be in (-75, 75)");
  Check(Finite(m.roll_deg) && std::abs(m.roll_deg) <= 180.0, "model.roll_deg",
        "must be in [-180, 180]");
  Check(Finite(m.yaw_deg) && std::abs(m.yaw_deg) <= 360.0, "model.yaw_deg",
        "must be in [-360, 360]");
  Check(Finite(m.fov_y_deg) && m.fov_y_deg > 10.0 && m.fov_y_deg < 170.0, "model.fov_y_deg",
        "must be in (10, 170) degrees");
  Check(Finite(m.k1), "model.k1", "must be finite");
  Check(Finite(m.k2), "model.k2", "must be finite");
  if (m.k1 != 0.0 || m.k2 != 0.0) {
    const internal::CameraGeometry g = internal::CameraGeometry::From(m);
    const double rd_corner = std::hypot(g.cx + 0.5, g.cy + 0.5) / g.f;
    Check(internal::DistortionMonotonic(rd_corner, m.k1, m.k2), "model.k1",
          "distortion (k1, k2) is not monotonic out to the image corner");
  }
  const Imperfections& im = imperfections;
  Check(Finite(im.noise_sigma) && im.noise_sigma >= 0.0 && im.noise_sigma <= 100.0,
        "imperfections.noise_sigma", "must be in [0, 100] levels");
  Check(Finite(im.vignetting) && im.vignetting >= 0.0 && im.vignetting < 1.0,
        "imperfections.vignetting", "must be in [0, 1)");
  Check(Finite(im.lighting_gradient) && std::abs(im.lighting_gradient) < 1.0,
        "imperfections.lighting_gradient", "must be in (-1, 1)");
  Check(Finite(im.flicker) && im.flicker >= 0.0 && im.flicker <= 0.5, "imperfections.flicker",
        "must be in [0, 0.5]");
  Check(Finite(im.exposure_s) && im.exposure_s >= 0.0 && im.exposure_s <= 0.1,
        "imperfections.exposure_s", "must be in [0, 0.1] s");
  Check(Finite(im.drop_rate) && im.drop_rate >= 0.0 && im.drop_rate <= 1.0,
        "imperfections.drop_rate", "must be in [0, 1]");
  Check(Finite(im.light_gain) && im.light_gain > 0.0 && im.light_gain <= 4.0,
        "imperfections.light_gain", "must be in (0, 4]");
  Check(im.max_blur_samples >= 1 && im.max_blur_samples <= 64, "imperfections.max_blur_samples",
        "must be in [1, 64]");
  Check(Finite(field.length_m) && field.length_m > 0, "field.length_m", "must be positive");
  Check(Finite(field.width_m) && field.width_m > 0, "field.width_m", "must be positive");
  Check(Finite(field.wall_height_m) && field.wall_height_m >= 0, "field.wall_height_m",
        "must be >= 0");
  Check(Finite(field.wall_thickness_m) && field.wall_thickness_m > 0, "field.wall_thickness_m",
        "must be positive");
  Check(Finite(field.goal_width_m) && field.goal_width_m > 0 && field.goal_width_m < field.width_m,
        "field.goal_width_m", "must be in (0, width_m)");
  Check(Finite(field.goal_depth_m) && field.goal_depth_m >= 0, "field.goal_depth_m",
        "must be >= 0");
  Check(Finite(field.line_width_m) && field.line_width_m > 0, "field.line_width_m",
        "must be positive");
  Check(Finite(robot.size_m) && robot.size_m > 0, "robot.size_m", "must be positive");
  Check(Finite(ball.radius_m) && ball.radius_m > 0, "ball.radius_m", "must be positive");
  for (size_t i = 0; i < palette.classes.size(); ++i) {
    const std::string& n = palette.classes[i].name;
    Check(IsColorClassName(n), "palette.classes",
          "a class name is lowercase letters, digits and _");
    for (size_t j = 0; j < i; ++j) {
      Check(palette.classes[j].name != n, "palette.classes." + n, "given twice");
    }
  }
  Check(palette.Find(kBallClass) != nullptr, "palette.ball", "missing");
  Check(patterns[0].robot_height_m == patterns[1].robot_height_m, "patterns.blue.robot.height_m",
        "the renderer draws both teams' robots at one height (the yellow pattern's)");
  for (const TeamColor t : {TeamColor::kYellow, TeamColor::kBlue}) {
    const RobotPattern& p = patterns[static_cast<size_t>(t)];
    const std::string field = std::string("patterns.") + TeamName(t);
    try {
      p.Validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("camera config: " + field + "." + e.what());
    }
    Check(std::abs(p.robot_size_m - robot.size_m) <= 1e-9, field + ".robot.size_m",
          "pattern " + p.name + " is for " + std::to_string(p.robot_size_m * 1000) +
              " mm robots, the simulated ones are " + std::to_string(robot.size_m * 1000) + " mm");
    Check(std::abs(p.ball_diameter_m - 2 * ball.radius_m) <= 1e-9, field + ".ball_diameter_m",
          "pattern " + p.name + " is for a " + std::to_string(p.ball_diameter_m * 1000) +
              " mm ball, the simulated one is " + std::to_string(2000 * ball.radius_m) + " mm");
    Check(palette.Find(TeamName(t)) != nullptr, "palette." + std::string(TeamName(t)), "missing");
    for (const std::string& c : IdColors(p)) {
      Check(palette.Find(c) != nullptr, field,
            "pattern " + p.name + " paints colour '" + c + "' that the palette lacks");
    }
  }
}

std::vector<ClassColor> DefaultClassColors() {
  // BGR; the comments give RGB.
  return {
      {"ball", {0, 120, 255}},           // orange 255,120,0
      {"yellow", {0, 230, 255}},         // 255,230,0
      {"blue", {255, 60, 0}},            // 0,60,255
      {"red", {0, 0, 230}},              // 230,0,0
      {"green", {0, 200, 0}},            // 0,200,0
      {"magenta", {230, 0, 230}},        // 230,0,230
      {"cyan", {220, 220, 0}},           // 0,220,220
      {"pink", {200, 150, 255}},         // 255,150,200
      {"sky_blue", {255, 200, 130}},     // 130,200,255
      {"light_green", {140, 255, 140}},  // 140,255,140
  };
}

const cv::Vec3b* Palette::Find(const std::string& name) const {
  for (const ClassColor& c : classes) {
    if (c.name == name) return &c.bgr;
  }
  return nullptr;
}

cv::Point2d ProjectPoint(const CameraModel& model, const Vec3& world) {
  const internal::CameraGeometry g = internal::CameraGeometry::From(model);
  const Vec3 p = g.ToCamera(world);
  if (!(p.z > 1e-9)) throw std::invalid_argument("Project: point is behind the camera");
  return g.NormToPixel(p.x / p.z, p.y / p.z);
}

std::vector<Vec3> LandmarkPoints(const FieldGeometry& f) {
  std::vector<Vec3> pts;
  for (const NamedLandmark& l : FieldLandmarks(f)) {
    if (l.calibration_target) pts.push_back(l.point);
  }
  return pts;
}

}  // namespace sb::camera
