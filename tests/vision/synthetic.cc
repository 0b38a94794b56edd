#include "tests/vision/synthetic.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

#include "common/angle.h"

namespace sb::vision::testing {
namespace {

constexpr int kShift = 8;  // sub-pixel bits for OpenCV drawing
constexpr double kScale = 1 << kShift;

cv::Point Fixed(const cv::Point2d& p) {
  return {static_cast<int>(std::lround(p.x * kScale)), static_cast<int>(std::lround(p.y * kScale))};
}

void FillQuad(cv::Mat& img, const Calibration& cam, Vec2 c, double theta, double half_x,
              double half_y, double z, const cv::Scalar& color) {
  const double co = std::cos(theta), si = std::sin(theta);
  std::vector<cv::Point> pts;
  const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
  for (int k = 0; k < 4; ++k) {
    // Subdivide each edge so distortion bends it.
    for (int s = 0; s < 4; ++s) {
      const double t = s / 4.0;
      const double lx = half_x * (sx[k] + t * (sx[(k + 1) % 4] - sx[k]));
      const double ly = half_y * (sy[k] + t * (sy[(k + 1) % 4] - sy[k]));
      pts.push_back(Fixed(cam.WorldToImage({c.x + co * lx - si * ly, c.y + si * lx + co * ly, z})));
    }
  }
  cv::fillPoly(img, std::vector<std::vector<cv::Point>>{pts}, color, cv::LINE_AA, kShift);
}

}  // namespace

Calibration TrueCamera(double height_m, double tilt_deg, double k1, double k2, double fov_y_deg) {
  CalibrationParams p;
  p.model = CalibModel::kCamera;
  p.image_size = {640, 480};
  const double f = 240.0 / std::tan(DegToRad(0.5 * fov_y_deg));
  p.camera_matrix = {f, f, 319.5, 239.5};
  p.distortion = {k1, k2};
  // Camera looks down: camera x = world x, camera y = world -y, camera z = world -z,
  // then tilted about world x.
  const cv::Matx33d r0(1, 0, 0, 0, -1, 0, 0, 0, -1);
  const double a = DegToRad(tilt_deg);
  const cv::Matx33d rx(1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a));
  const cv::Matx33d r_cw = r0 * rx.t();  // world -> camera
  cv::Vec3d rvec;
  cv::Rodrigues(r_cw, rvec);
  const cv::Vec3d c(0, 0, height_m);
  const cv::Vec3d t = -(r_cw * c);
  p.rvec = {rvec[0], rvec[1], rvec[2]};
  p.tvec = {t[0], t[1], t[2]};
  return Calibration::FromParams(p);
}

std::vector<PointPair> Landmarks(const Calibration& cam, const FieldGeometry& f) {
  std::vector<Vec3> w;
  const double hx = f.HalfLength(), hy = f.HalfWidth();
  // A grid of floor marks (line crossings, free-ball marks, ...) and wall tops.
  for (double x = -hx; x <= hx + 1e-9; x += hx / 4) {
    for (double y = -hy; y <= hy + 1e-9; y += hy / 3) w.push_back({x, y, 0});
  }
  for (double x = -hx; x <= hx + 1e-9; x += hx / 2) {
    w.push_back({x, hy + 0.01, f.wall_height_m});
    w.push_back({x, -hy - 0.01, f.wall_height_m});
  }
  for (double y = -hy; y <= hy + 1e-9; y += hy / 2) {
    w.push_back({hx + 0.01, y, f.wall_height_m});
    w.push_back({-hx - 0.01, y, f.wall_height_m});
  }
  std::vector<PointPair> out;
  for (const Vec3& p : w) {
    const cv::Point2d q = cam.WorldToImage(p);
    if (q.x < 0 || q.y < 0 || q.x > 639 || q.y > 479) continue;
    out.push_back({q.x, q.y, p.x, p.y, p.z});
  }
  return out;
}

cv::Mat Draw(const Calibration& cam, const Scene& scene, const Look& look,
             const FieldGeometry& field, const RobotParams& robot, const BallParams& ball) {
  cv::Mat img(cam.image_size(), CV_8UC3, cv::Scalar(0, 0, 0));
  if (look.lines) {
    const double hx = field.HalfLength(), hy = field.HalfWidth();
    const std::vector<std::pair<Vec2, Vec2>> segs = {{{-hx, -hy}, {hx, -hy}},
                                                     {{hx, -hy}, {hx, hy}},
                                                     {{hx, hy}, {-hx, hy}},
                                                     {{-hx, hy}, {-hx, -hy}},
                                                     {{0, -hy}, {0, hy}}};
    for (const auto& [a, b] : segs) {
      cv::line(img, Fixed(cam.WorldToImage({a.x, a.y, 0})), Fixed(cam.WorldToImage({b.x, b.y, 0})),
               cv::Scalar(255, 255, 255), 2, cv::LINE_AA, kShift);
    }
  }
  for (const auto& [id, pose] : scene.robots) {
    const double top = robot.size_m;
    const double half = 0.5 * robot.size_m, ph = 0.015, off = 0.0175;
    FillQuad(img, cam, {pose.x, pose.y}, pose.theta, half, half, top, cv::Scalar(60, 60, 60));
    FillQuad(img, cam, {pose.x, pose.y}, pose.theta, half - 0.002, half - 0.002, top,
             cv::Scalar(10, 10, 10));
    const double c = std::cos(pose.theta), s = std::sin(pose.theta);
    const cv::Scalar team =
        id.team == TeamColor::kYellow ? cv::Scalar(0, 230, 255) : cv::Scalar(255, 60, 0);
    const cv::Scalar ids[3] = {cv::Scalar(0, 0, 230), cv::Scalar(0, 200, 0),
                               cv::Scalar(230, 0, 230)};
    FillQuad(img, cam, {pose.x - off * c, pose.y - off * s}, pose.theta, ph, ph, top, team);
    FillQuad(img, cam, {pose.x + off * c, pose.y + off * s}, pose.theta, ph, ph, top, ids[id.id]);
  }
  if (scene.ball) {
    const Vec3 bc{scene.ball->x, scene.ball->y, ball.radius_m};
    const cv::Point2d p = cam.WorldToImage(bc);
    const cv::Point2d px = cam.WorldToImage({bc.x + ball.radius_m, bc.y, bc.z});
    const cv::Point2d py = cam.WorldToImage({bc.x, bc.y + ball.radius_m, bc.z});
    const double r = 0.5 * (cv::norm(px - p) + cv::norm(py - p));
    const double blur = Norm(scene.ball_blur);
    if (blur < 1e-9) {
      cv::circle(img, Fixed(p), static_cast<int>(std::lround(r * kScale)), cv::Scalar(0, 120, 255),
                 -1, cv::LINE_AA, kShift);
    } else {
      // Streak: average of discs along the displacement, centred on the ball.
      cv::Mat acc(img.size(), CV_32FC3, cv::Scalar(0, 0, 0));
      const int n = 12;
      for (int k = 0; k < n; ++k) {
        const double t = (k + 0.5) / n - 0.5;
        const cv::Point2d q =
            cam.WorldToImage({bc.x + t * scene.ball_blur.x, bc.y + t * scene.ball_blur.y, bc.z});
        cv::Mat one = img.clone();
        cv::circle(one, Fixed(q), static_cast<int>(std::lround(r * kScale)),
                   cv::Scalar(0, 120, 255), -1, cv::LINE_AA, kShift);
        cv::accumulate(one, acc);
      }
      acc.convertTo(img, CV_8UC3, 1.0 / n);
    }
  }
  if (look.gain != 1.0 || look.noise_sigma > 0) {
    cv::Mat f;
    img.convertTo(f, CV_32FC3, look.gain);
    if (look.noise_sigma > 0) {
      cv::Mat noise(img.size(), CV_32FC3);
      cv::RNG rng(look.seed);
      rng.fill(noise, cv::RNG::NORMAL, 0.0, look.noise_sigma);
      f += noise;
    }
    f.convertTo(img, CV_8UC3);  // saturating
  }
  return img;
}

}  // namespace sb::vision::testing
