#include "sim/camera/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "common/angle.h"
#include "common/hash.h"
#include "common/rng.h"
#include "sim/camera/camera_geometry.h"

namespace sb::camera {
namespace {

using internal::CameraGeometry;

constexpr std::uint64_t kImperfectionStream = 0xCA3E'7A00ull;  // Derive() stream of the camera
constexpr double kSmearPxPerSample = 1.0;  // motion blur: one time sample per pixel moved

/// A body at one time sample, in a form ready for ray tests.
struct BodySample {
  bool sphere = false;
  double x = 0, y = 0, z = 0;  ///< centre (sphere) or footprint centre (box)
  double c = 1, s = 0;         ///< cos / sin of the box heading
};

/// Where one ray crosses the robot-top plane and the floor (shared by all boxes).
struct RayPlanes {
  double dd = 0;                                 ///< |d|^2
  double t_top = 0, top_x = 0, top_y = 0;        ///< crossing of z = robot height
  double t_floor = 0, floor_x = 0, floor_y = 0;  ///< crossing of z = 0
};

/// A body over the exposure.
struct Body {
  bool sphere = false;
  int index = 0;    ///< robot index (box) or -1 (ball)
  Pose2 pose;       ///< at the capture tick
  Twist twist;      ///< velocity used over the exposure
  cv::Rect roi;     ///< conservative pixel box over the exposure
  int samples = 1;  ///< time samples it needs
};

/// p <- sat(round(p * gq / 128) + nz) over n bytes (nz null: no noise).
void ApplyGainAndNoise(std::uint8_t* px, const std::int8_t* nz, size_t n, std::uint16_t gq16) {
  if (nz) {
    for (size_t i = 0; i < n; ++i) {
      const auto p = static_cast<std::uint16_t>(px[i]);
      const auto scaled = static_cast<std::int16_t>(static_cast<std::uint16_t>(p * gq16 + 64) >> 7);
      const auto val = static_cast<std::int16_t>(scaled + nz[i]);
      px[i] = static_cast<std::uint8_t>(val < 0 ? 0 : (val > 255 ? 255 : val));
    }
  } else {
    for (size_t i = 0; i < n; ++i) {
      const auto p = static_cast<std::uint16_t>(px[i]);
      const auto val = static_cast<std::uint16_t>(static_cast<std::uint16_t>(p * gq16 + 64) >> 7);
      px[i] = static_cast<std::uint8_t>(val > 255 ? 255 : val);
    }
  }
}

}  // namespace

/// See renderer.h. Everything here is written once, in BuildStaticScene.
class StaticScene {
 public:
  CameraConfig cfg;  ///< the config it was built from (its key fields are what count)
  std::uint64_t key = 0;
  CameraGeometry geom;
  cv::Mat background;              ///< CV_8UC3, distorted + vignetted static scene
  cv::Mat gain;                    ///< CV_32F vignetting / lighting gain (empty: none)
  std::vector<float> rays;         ///< (W+1)(H+1) x 3 world ray directions at pixel corners
  std::vector<std::int8_t> noise;  ///< bank of quantised N(0, sigma) samples, 2 frames long

  void BuildBackground();
  void BuildRays();
  void BuildGain();
  void BuildNoise();
};

struct Renderer::Impl {
  CameraConfig cfg;
  std::uint64_t seed = 0;
  std::shared_ptr<const StaticScene> scene;
  const StaticScene* sc = nullptr;              ///< scene.get()
  cv::Vec3f ball_color, top_color, side_color;  ///< float palette
  struct Painted {
    PatternShape shape;
    cv::Vec3f color;
  };
  std::array<std::vector<Painted>, kNumRobots> tops;  ///< per robot: team shape, then ID shapes
  double half = 0, height = 0, radius = 0;

  bool ProjectSafe(const Vec3& w, cv::Point2d* px) const;
  void BodyRoi(Body* b) const;
  BodySample SampleAt(const Body& b, double tau) const;
  void DrawRoi(const cv::Rect& roi, const std::vector<const Body*>& bodies, cv::Mat* out) const;
  void Shade(const BodySample& s, int kind, const double o[3], const double d[3],
             const RayPlanes& rp, double* best_t, cv::Vec3f* color) const;
  Frame Draw(const WorldState& state, const std::vector<cv::Rect>* windows) const;
};

void StaticScene::BuildBackground() {
  const int w = geom.width, h = geom.height;
  const int ss = 2;  // supersampled once, box-filtered: anti-aliased lines
  if (!geom.distorted()) {
    background = internal::RenderStaticScene(cfg, geom, {w, h}, geom.f, geom.cx, geom.cy, ss);
    return;
  }
  // Undistorted source image large enough for every output pixel, then an
  // exact remap: output pixel (u, v) samples the pinhole image at the
  // undistorted point of (u, v) (the inverse of Project's distortion).
  cv::Mat mx(h, w, CV_32F), my(h, w, CV_32F);
  double umin = 0, umax = w - 1, vmin = 0, vmax = h - 1;
  std::vector<cv::Point2d> norm(static_cast<size_t>(w) * h);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const cv::Point2d n = geom.PixelToNorm(u, v);
      norm[static_cast<size_t>(v) * w + u] = n;
      const double us = geom.f * n.x + geom.cx, vs = geom.f * n.y + geom.cy;
      umin = std::min(umin, us);
      umax = std::max(umax, us);
      vmin = std::min(vmin, vs);
      vmax = std::max(vmax, vs);
    }
  }
  const int pad = 3;
  const double ox = std::floor(-umin) + pad, oy = std::floor(-vmin) + pad;
  const int ws = static_cast<int>(std::ceil(umax + ox)) + pad + 1;
  const int hs = static_cast<int>(std::ceil(vmax + oy)) + pad + 1;
  const cv::Mat src =
      internal::RenderStaticScene(cfg, geom, {ws, hs}, geom.f, geom.cx + ox, geom.cy + oy, ss);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const cv::Point2d& n = norm[static_cast<size_t>(v) * w + u];
      mx.at<float>(v, u) = static_cast<float>(geom.f * n.x + geom.cx + ox);
      my.at<float>(v, u) = static_cast<float>(geom.f * n.y + geom.cy + oy);
    }
  }
  cv::remap(src, background, mx, my, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
}

void StaticScene::BuildRays() {
  const int w = geom.width, h = geom.height;
  rays.resize(static_cast<size_t>(w + 1) * (h + 1) * 3);
  for (int j = 0; j <= h; ++j) {
    for (int i = 0; i <= w; ++i) {
      // Corner (i, j) sits at pixel coordinates (i - 0.5, j - 0.5).
      const cv::Point2d n = geom.PixelToNorm(i - 0.5, j - 0.5);
      const Vec3 d = geom.DirToWorld({n.x, n.y, 1.0});
      float* r = &rays[(static_cast<size_t>(j) * (w + 1) + i) * 3];
      r[0] = static_cast<float>(d.x);
      r[1] = static_cast<float>(d.y);
      r[2] = static_cast<float>(d.z);
    }
  }
}

void StaticScene::BuildGain() {
  const Imperfections& im = cfg.imperfections;
  if (im.vignetting == 0.0 && im.lighting_gradient == 0.0 && im.light_gain == 1.0) return;
  const int w = geom.width, h = geom.height;
  gain.create(h, w, CV_32F);
  const double r2c = geom.cx * geom.cx + geom.cy * geom.cy;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const double du = u - geom.cx, dv = v - geom.cy;
      double g = 1.0 - im.vignetting * (du * du + dv * dv) / (r2c > 0 ? r2c : 1.0);
      g *= 1.0 + im.lighting_gradient * du / (geom.cx > 0 ? geom.cx : 1.0);
      g *= im.light_gain;
      gain.at<float>(v, u) = static_cast<float>(g);
    }
  }
  cv::Mat f;
  background.convertTo(f, CV_32FC3);
  cv::Mat g3;
  cv::merge(std::vector<cv::Mat>{gain, gain, gain}, g3);
  cv::multiply(f, g3, f);
  f.convertTo(background, CV_8UC3);  // rounds and saturates
}

void StaticScene::BuildNoise() {
  const double sigma = cfg.imperfections.noise_sigma;
  if (sigma == 0.0) return;
  // A bank two frames long; each frame reads a window at an offset drawn from
  // (seed, tick), so pixel i of a frame is bank[offset + i] whatever else is
  // drawn. Each frame's noise is i.i.d. N(0, sigma) per sample (quantised);
  // frames share shifted windows, so noise is not independent between frames.
  // The bank itself depends on sigma only, so every match shares it.
  Rng rng(Derive(kImperfectionStream, 0xB0A4ull));
  const size_t n = static_cast<size_t>(geom.width) * geom.height * 3 * 2;
  noise.resize(n);
  auto quantise = [&](double g) {
    return static_cast<std::int8_t>(std::clamp(std::round(sigma * g), -127.0, 127.0));
  };
  for (size_t i = 0; i < n; i += 2) {
    // Box-Muller using both outputs (u1 in (0, 1] so the log is finite).
    const double u1 = 1.0 - Uniform(rng, 0.0, 1.0);
    const double u2 = Uniform(rng, 0.0, 1.0);
    const double rad = std::sqrt(-2.0 * std::log(u1));
    noise[i] = quantise(rad * std::cos(2.0 * kPi * u2));
    if (i + 1 < n) noise[i + 1] = quantise(rad * std::sin(2.0 * kPi * u2));
  }
}

bool Renderer::Impl::ProjectSafe(const Vec3& w, cv::Point2d* px) const {
  const Vec3 p = sc->geom.ToCamera(w);
  if (!(p.z > 1e-6)) return false;
  *px = sc->geom.NormToPixel(p.x / p.z, p.y / p.z);
  return true;
}

BodySample Renderer::Impl::SampleAt(const Body& b, double tau) const {
  BodySample s;
  s.sphere = b.sphere;
  s.x = b.pose.x + b.twist.vx * tau;
  s.y = b.pose.y + b.twist.vy * tau;
  s.z = b.sphere ? radius : 0.0;
  const double th = b.pose.theta + b.twist.omega * tau;
  s.c = std::cos(th);
  s.s = std::sin(th);
  return s;
}

void Renderer::Impl::BodyRoi(Body* b) const {
  const double e = cfg.imperfections.exposure_s;
  const int steps = e > 0 ? 8 : 0;  // exposure end points and instants between them
  double umin = 1e30, umax = -1e30, vmin = 1e30, vmax = -1e30;
  bool any = false;
  cv::Point2d first, last;
  for (int k = 0; k <= steps; ++k) {
    const double tau = steps ? e * (static_cast<double>(k) / steps - 0.5) : 0.0;
    const BodySample s = SampleAt(*b, tau);
    const double r = b->sphere ? radius : half;
    const double z0 = 0.0, z1 = b->sphere ? 2.0 * radius : height;
    for (int cz = 0; cz < 2; ++cz) {
      for (int cx = -1; cx <= 1; cx += 2) {
        for (int cy = -1; cy <= 1; cy += 2) {
          const double lx = cx * r, ly = cy * r;
          const Vec3 w{s.x + s.c * lx - s.s * ly, s.y + s.s * lx + s.c * ly, cz ? z1 : z0};
          cv::Point2d px;
          if (!ProjectSafe(w, &px)) continue;
          any = true;
          umin = std::min(umin, px.x);
          umax = std::max(umax, px.x);
          vmin = std::min(vmin, px.y);
          vmax = std::max(vmax, px.y);
        }
      }
    }
    cv::Point2d c;
    if (ProjectSafe({s.x, s.y, b->sphere ? radius : height}, &c)) {
      if (k == 0) first = c;
      last = c;
    }
  }
  if (!any || umax < -2 || vmax < -2 || umin > sc->geom.width + 1 || vmin > sc->geom.height + 1) {
    b->roi = cv::Rect();
    return;
  }
  const int pad = 2;  // distortion bends the box edges between the corners
  const int u0 = std::max(0, static_cast<int>(std::floor(umin)) - pad);
  const int v0 = std::max(0, static_cast<int>(std::floor(vmin)) - pad);
  const int u1 = std::min(sc->geom.width, static_cast<int>(std::ceil(umax)) + pad + 1);
  const int v1 = std::min(sc->geom.height, static_cast<int>(std::ceil(vmax)) + pad + 1);
  b->roi = (u1 > u0 && v1 > v0) ? cv::Rect(u0, v0, u1 - u0, v1 - v0) : cv::Rect();
  // Time samples: about one per pixel of smear (centre travel plus the
  // rotation of the box corners), capped.
  double smear = std::hypot(last.x - first.x, last.y - first.y);
  if (!b->sphere)
    smear += std::abs(b->twist.omega) * e * half * std::sqrt(2.0) * sc->geom.f / sc->geom.c.z;
  const int cap = cfg.imperfections.max_blur_samples;
  b->samples = std::clamp(static_cast<int>(std::ceil(smear / kSmearPxPerSample)), 1, cap);
}

void Renderer::Impl::Shade(const BodySample& s, int kind, const double o[3], const double d[3],
                           const RayPlanes& rp, double* best_t, cv::Vec3f* color) const {
  if (s.sphere) {
    const double ocx = o[0] - s.x, ocy = o[1] - s.y, ocz = o[2] - s.z;
    const double b = ocx * d[0] + ocy * d[1] + ocz * d[2];
    const double c = ocx * ocx + ocy * ocy + ocz * ocz - radius * radius;
    const double disc = b * b - rp.dd * c;
    if (disc < 0) return;
    const double t = (-b - std::sqrt(disc)) / rp.dd;
    if (t <= 0 || t >= *best_t) return;
    *best_t = t;
    // Lambert shading with a light above the pitch, a little off-axis.
    const double nx = (ocx + t * d[0]) / radius, ny = (ocy + t * d[1]) / radius,
                 nz = (ocz + t * d[2]) / radius;
    constexpr double kLx = 0.2, kLy = 0.3, kLz = 0.932737905;  // unit vector
    const double lambert = std::max(0.0, nx * kLx + ny * kLy + nz * kLz);
    *color = ball_color * static_cast<float>(0.35 + 0.65 * lambert);
    return;
  }
  // Box: the ray enters through the top (z = height) or, failing that, through
  // a side between the top plane and the floor; both plane crossings are
  // shared by every robot, so the common case needs no division.
  if (rp.t_top >= *best_t) return;
  const double ax = rp.top_x - s.x, ay = rp.top_y - s.y;
  const double lx = s.c * ax + s.s * ay, ly = -s.s * ax + s.c * ay;
  if (std::abs(lx) <= half && std::abs(ly) <= half) {
    *best_t = rp.t_top;
    for (const Painted& p : tops[static_cast<size_t>(kind)]) {
      if (p.shape.Contains(lx, ly)) {
        *color = p.color;
        return;
      }
    }
    *color = top_color;
    return;
  }
  const double bx = rp.floor_x - s.x, by = rp.floor_y - s.y;
  const double fx = s.c * bx + s.s * by, fy = -s.s * bx + s.c * by;
  if ((lx < -half && fx < -half) || (lx > half && fx > half) || (ly < -half && fy < -half) ||
      (ly > half && fy > half)) {
    return;
  }
  // Segment top -> floor against the square |x|, |y| <= half (parameter q in [0, 1]).
  double q_in = 0.0, q_out = 1.0;
  int axis = -1;
  const double p0[2] = {lx, ly}, dp[2] = {fx - lx, fy - ly};
  for (int a = 0; a < 2; ++a) {
    if (dp[a] == 0.0) {
      if (std::abs(p0[a]) > half) return;
      continue;
    }
    double q0 = (-half - p0[a]) / dp[a], q1 = (half - p0[a]) / dp[a];
    if (q0 > q1) std::swap(q0, q1);
    if (q0 > q_in) {
      q_in = q0;
      axis = a;
    }
    q_out = std::min(q_out, q1);
  }
  if (axis < 0 || q_in > q_out) return;
  const double t = rp.t_top + q_in * (rp.t_floor - rp.t_top);
  if (t >= *best_t) return;
  *best_t = t;
  *color = side_color * (axis == 0 ? 0.8f : 0.65f);
}

void Renderer::Impl::DrawRoi(const cv::Rect& roi, const std::vector<const Body*>& bodies,
                             cv::Mat* out) const {
  // Samples sit on the pixel corners (shared by four pixels, so about one ray
  // per pixel per time sample); a pixel is the mean of its four corners, i.e.
  // 2 x 2 anti-aliasing centred on the pixel. Time samples are stratified
  // over the exposure, centred on the capture tick.
  int mt = 1;
  for (const Body* b : bodies) mt = std::max(mt, b->samples);
  const double e = cfg.imperfections.exposure_s;
  const size_t nb = bodies.size();
  std::vector<BodySample> at(static_cast<size_t>(mt) * nb);
  for (int k = 0; k < mt; ++k) {
    const double tau = mt > 1 ? e * ((k + 0.5) / mt - 0.5) : 0.0;
    for (size_t i = 0; i < nb; ++i) at[k * nb + i] = SampleAt(*bodies[i], tau);
  }
  const int gw = roi.width + 1, gh = roi.height + 1;
  std::vector<cv::Vec4f> acc(static_cast<size_t>(gw) * gh, cv::Vec4f(0, 0, 0, 0));  // b, g, r, hits
  std::vector<char> inside(nb);
  const int w1 = sc->geom.width + 1;
  const double o[3] = {sc->geom.c.x, sc->geom.c.y, sc->geom.c.z};
  for (int j = 0; j < gh; ++j) {
    const int cv_ = roi.y + j;
    for (int i = 0; i < gw; ++i) {
      const int cu = roi.x + i;
      // A corner belongs to the body's box if any pixel touching it does.
      for (size_t b = 0; b < nb; ++b) {
        const cv::Rect& r = bodies[b]->roi;
        inside[b] = static_cast<char>(cu >= r.x && cu <= r.x + r.width && cv_ >= r.y &&
                                      cv_ <= r.y + r.height);
      }
      const float* rf = &sc->rays[(static_cast<size_t>(cv_) * w1 + cu) * 3];
      const double d[3] = {rf[0], rf[1], rf[2]};
      if (!(d[2] < 0.0)) continue;  // bodies are below the camera: upward rays miss them
      RayPlanes rp;
      rp.dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      const double inv_dz = 1.0 / d[2];
      rp.t_top = (height - o[2]) * inv_dz;
      rp.top_x = o[0] + rp.t_top * d[0];
      rp.top_y = o[1] + rp.t_top * d[1];
      rp.t_floor = -o[2] * inv_dz;
      rp.floor_x = o[0] + rp.t_floor * d[0];
      rp.floor_y = o[1] + rp.t_floor * d[1];
      cv::Vec4f& a = acc[static_cast<size_t>(j) * gw + i];
      for (int k = 0; k < mt; ++k) {
        double best = 1e30;
        cv::Vec3f col;
        for (size_t b = 0; b < nb; ++b) {
          if (inside[b]) Shade(at[k * nb + b], bodies[b]->index, o, d, rp, &best, &col);
        }
        if (best < 1e30) a += cv::Vec4f(col[0], col[1], col[2], 1.0f);
      }
    }
  }
  const float inv = 1.0f / static_cast<float>(4 * mt);
  for (int y = 0; y < roi.height; ++y) {
    const int v = roi.y + y;
    const cv::Vec3b* bg = sc->background.ptr<cv::Vec3b>(v);
    cv::Vec3b* dst = out->ptr<cv::Vec3b>(v);
    const float* g = sc->gain.empty() ? nullptr : sc->gain.ptr<float>(v);
    const cv::Vec4f* a0 = &acc[static_cast<size_t>(y) * gw];
    const cv::Vec4f* a1 = a0 + gw;
    for (int x = 0; x < roi.width; ++x) {
      const int u = roi.x + x;
      const cv::Vec4f s = a0[x] + a0[x + 1] + a1[x] + a1[x + 1];
      if (s[3] == 0.0f) continue;  // no body here: *out already holds the background
      const float gu = g ? g[u] : 1.0f;
      const float miss = 1.0f - s[3] * inv;
      for (int c = 0; c < 3; ++c) {
        const float val = gu * s[c] * inv + miss * static_cast<float>(bg[u][c]) + 0.5f;
        dst[u][c] = static_cast<std::uint8_t>(std::clamp(val, 0.0f, 255.0f));
      }
    }
  }
}

std::uint64_t StaticSceneKey(const CameraConfig& c) {
  Fnv1a h;
  const CameraModel& m = c.model;
  h.Add(static_cast<std::uint64_t>(m.width_px));
  h.Add(static_cast<std::uint64_t>(m.height_px));
  for (double v : {m.position.x, m.position.y, m.position.z, m.tilt_deg, m.roll_deg, m.yaw_deg,
                   m.fov_y_deg, m.k1, m.k2}) {
    h.Add(v);
  }
  const Palette& p = c.palette;
  for (const cv::Vec3b& v : {p.field, p.line, p.wall, p.wall_top, p.surround}) {
    h.Add(static_cast<std::uint64_t>(v[0] | v[1] << 8 | v[2] << 16));
  }
  const FieldGeometry& f = c.field;
  for (double v : {f.length_m, f.width_m, f.wall_height_m, f.wall_thickness_m, f.corner_m,
                   f.goal_width_m, f.goal_depth_m, f.goal_area_width_m, f.goal_area_depth_m,
                   f.center_circle_radius_m, f.line_width_m}) {
    h.Add(v);
  }
  const Imperfections& im = c.imperfections;
  for (double v : {im.vignetting, im.lighting_gradient, im.noise_sigma, im.light_gain}) h.Add(v);
  return h.value();
}

std::shared_ptr<const StaticScene> BuildStaticScene(const CameraConfig& config) {
  config.Validate();
  auto s = std::make_shared<StaticScene>();
  s->cfg = config;
  s->key = StaticSceneKey(config);
  s->geom = CameraGeometry::From(config.model);
  s->BuildBackground();
  s->BuildRays();
  s->BuildGain();
  s->BuildNoise();
  return s;
}

Renderer::Renderer(const CameraConfig& config, std::uint64_t seed)
    : Renderer(config, seed, BuildStaticScene(config)) {}

Renderer::Renderer(const CameraConfig& config, std::uint64_t seed,
                   std::shared_ptr<const StaticScene> scene)
    : impl_(std::make_unique<Impl>()) {
  config.Validate();
  if (!scene || scene->key != StaticSceneKey(config)) {
    throw std::invalid_argument("Renderer: static scene built for another camera config");
  }
  Impl& m = *impl_;
  m.cfg = config;
  m.seed = seed;
  m.scene = std::move(scene);
  m.sc = m.scene.get();
  m.half = 0.5 * config.robot.size_m;
  m.height = config.patterns[0].robot_height_m;  // Validate: both patterns share it
  m.radius = config.ball.radius_m;
  const Palette& p = config.palette;
  const auto vec = [](const cv::Vec3b& c) { return cv::Vec3f(c[0], c[1], c[2]); };
  m.ball_color = vec(*p.Find(kBallClass));
  m.top_color = vec(p.robot_top);
  m.side_color = vec(p.robot_side);
  for (int i = 0; i < kNumRobots; ++i) {
    const RobotId rid = RobotAt(i);
    const RobotPattern& pat = config.patterns[static_cast<size_t>(rid.team)];
    m.tops[static_cast<size_t>(i)].push_back({pat.team, vec(*p.Find(TeamName(rid.team)))});
    for (const PatternShape& sh : pat.ids[static_cast<size_t>(rid.id)]) {
      m.tops[static_cast<size_t>(i)].push_back({sh, vec(*p.Find(sh.color))});
    }
  }
}

Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

Frame Renderer::Impl::Draw(const WorldState& state, const std::vector<cv::Rect>* windows) const {
  const Impl& m = *this;
  auto finite = [](double v) { return std::isfinite(v); };
  for (int i = 0; i < kNumRobots; ++i) {
    const RobotState& r = state.robots[i];
    if (!r.active) continue;
    if (!finite(r.pose.x) || !finite(r.pose.y) || !finite(r.pose.theta) || !finite(r.twist.vx) ||
        !finite(r.twist.vy) || !finite(r.twist.omega)) {
      throw std::invalid_argument("Render: robot " + std::to_string(i) + " pose/twist not finite");
    }
  }
  if (!finite(state.ball.pos.x) || !finite(state.ball.pos.y) || !finite(state.ball.vel.x) ||
      !finite(state.ball.vel.y)) {
    throw std::invalid_argument("Render: ball position/velocity not finite");
  }
  const Imperfections& im = m.cfg.imperfections;
  Frame frame;
  frame.capture_tick = state.tick;
  // Per-frame randomness: seed + tick only, so a frame does not depend on
  // which frames were rendered before it.
  Rng rng(Derive(Derive(m.seed, kImperfectionStream), static_cast<std::uint64_t>(state.tick)));
  const double drop_u = Uniform(rng, 0.0, 1.0);
  const double flicker_g = Gaussian(rng);
  const std::uint64_t noise_off = rng();
  if (im.drop_rate > 0 && drop_u < im.drop_rate) {
    frame.dropped = true;
    return frame;
  }

  // Bodies and their pixel boxes over the exposure.
  std::vector<Body> bodies;
  bodies.reserve(kNumRobots + 1);
  const double e = im.exposure_s;
  for (int i = 0; i < kNumRobots; ++i) {
    const RobotState& r = state.robots[i];
    if (!r.active) continue;
    Body b;
    b.index = i;
    b.pose = r.pose;
    b.twist = e > 0 ? r.twist : Twist{};
    bodies.push_back(b);
  }
  {
    Body b;
    b.sphere = true;
    b.index = -1;
    b.pose = {state.ball.pos.x, state.ball.pos.y, 0.0};
    if (e > 0) b.twist = {state.ball.vel.x, state.ball.vel.y, 0.0};
    bodies.push_back(b);
  }
  for (Body& b : bodies) m.BodyRoi(&b);

  // Which pixels to fill: all, or the windows' tiles grown by the whole box
  // (plus the 1-pixel ring region growing looks at) of every body reaching
  // them, until no other body reaches the grown set.
  const int w = m.sc->geom.width, h = m.sc->geom.height;
  std::vector<char> drawn(bodies.size(), 1);
  if (windows) {
    frame.valid = TileMask(w, h);
    for (const cv::Rect& r : *windows) {
      const cv::Rect c = r & cv::Rect(0, 0, w, h);
      if (!c.empty()) frame.valid.Add(c.x, c.y, c.x + c.width, c.y + c.height);
    }
    std::fill(drawn.begin(), drawn.end(), 0);
    for (bool grew = true; grew;) {
      grew = false;
      for (size_t i = 0; i < bodies.size(); ++i) {
        const cv::Rect& r = bodies[i].roi;
        if (drawn[i] || r.empty()) continue;
        if (!frame.valid.Any(r.x - 1, r.y - 1, r.x + r.width + 1, r.y + r.height + 1)) continue;
        frame.valid.Add(r.x - 1, r.y - 1, r.x + r.width + 1, r.y + r.height + 1);
        drawn[i] = 1;
        grew = true;
      }
    }
  }
  // Byte runs [begin, end) of the frame to fill, row by row.
  std::vector<std::pair<size_t, size_t>> runs;
  if (windows) {
    constexpr int kT = TileMask::kTile;
    for (int r = 0; r < frame.valid.rows(); ++r) {
      for (int c = 0; c < frame.valid.cols();) {
        if (!frame.valid.Tile(c, r)) {
          ++c;
          continue;
        }
        int c1 = c;
        while (c1 < frame.valid.cols() && frame.valid.Tile(c1, r)) ++c1;
        const int u0 = c * kT, u1 = std::min(w, c1 * kT);
        for (int v = r * kT; v < std::min(h, (r + 1) * kT); ++v) {
          runs.emplace_back((static_cast<size_t>(v) * w + u0) * 3,
                            (static_cast<size_t>(v) * w + u1) * 3);
        }
        c = c1;
      }
    }
    frame.bgr.create(h, w, CV_8UC3);
    for (const auto& [r0, r1] : runs) {
      std::memcpy(frame.bgr.data + r0, m.sc->background.data + r0, r1 - r0);
    }
  } else {
    frame.bgr = m.sc->background.clone();
    runs.emplace_back(0, frame.bgr.total() * 3);
  }

  // Each pixel is recomputed from the background with every body whose box
  // covers it, so overlapping boxes give the same answer twice (idempotent),
  // and a body's pixels do not depend on which other bodies were drawn.
  std::vector<const Body*> near;
  for (size_t bi = 0; bi < bodies.size(); ++bi) {
    const Body& b = bodies[bi];
    if (b.roi.empty() || !drawn[bi]) continue;
    near.clear();
    for (const Body& o : bodies) {
      if (!o.roi.empty() && (o.roi & b.roi).area() > 0) near.push_back(&o);
    }
    m.DrawRoi(b.roi, near, &frame.bgr);
  }

  // Global flicker and pixel noise in one pass (fixed point, saturating). Byte
  // i of the frame always takes noise sample nz[i]: the same in any run.
  const bool noisy = !m.sc->noise.empty();
  const bool flick = im.flicker > 0;
  if (noisy || flick) {
    const double g = flick ? std::clamp(1.0 + im.flicker * flicker_g, 0.5, 1.5) : 1.0;
    const size_t n = static_cast<size_t>(w) * h * 3;
    // Gain in 1/128 steps so p * gq stays in 16 bits (gq <= 192); the loops vectorise.
    const auto gq16 = static_cast<std::uint16_t>(std::lround(g * 128.0));
    const std::int8_t* nz0 =
        noisy ? m.sc->noise.data() + noise_off % (m.sc->noise.size() - n + 1) : nullptr;
    for (const auto& [r0, r1] : runs) {
      std::uint8_t* px = frame.bgr.data + r0;
      const size_t len = r1 - r0;
      ApplyGainAndNoise(px, noisy ? nz0 + r0 : nullptr, len, gq16);
    }
  }
  return frame;
}

Frame Renderer::Render(const WorldState& state) { return impl_->Draw(state, nullptr); }

Frame Renderer::RenderWindows(const WorldState& state, const std::vector<cv::Rect>& windows) {
  return impl_->Draw(state, &windows);
}

cv::Point2d Renderer::Project(const Vec3& world) const {
  const Vec3 p = impl_->sc->geom.ToCamera(world);
  if (!(p.z > 1e-9)) throw std::invalid_argument("Project: point is behind the camera");
  return impl_->sc->geom.NormToPixel(p.x / p.z, p.y / p.z);
}

const CameraConfig& Renderer::config() const { return impl_->cfg; }
std::uint64_t Renderer::seed() const { return impl_->seed; }
const cv::Mat& Renderer::background() const { return impl_->sc->background; }

std::vector<CalibrationPoint> CalibrationTargets(const Renderer& renderer) {
  std::vector<CalibrationPoint> out;
  const CameraModel& m = renderer.config().model;
  for (const Vec3& w : LandmarkPoints(renderer.config().field)) {
    cv::Point2d px;
    try {
      px = renderer.Project(w);
    } catch (const std::invalid_argument&) {
      continue;  // behind the camera: not in the image
    }
    if (px.x < 0 || px.y < 0 || px.x > m.width_px - 1 || px.y > m.height_px - 1) continue;
    out.push_back({px.x, px.y, w.x, w.y, w.z});
  }
  return out;
}

}  // namespace sb::camera
