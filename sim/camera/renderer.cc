#include "sim/camera/renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <opencv2/imgproc.hpp>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "common/angle.h"
#include "common/hash.h"
#include "common/rng.h"
#include "sim/camera/camera_geometry.h"

namespace sb::camera {
namespace {

using internal::CameraGeometry;

constexpr std::uint64_t kImperfectionStream = 0xCA3E'7A00ull;  // Derive() stream of the camera
constexpr double kSmearPxPerSample = 1.0;  // motion blur: one time sample per pixel moved
constexpr int kGroup = 4;  // corners on a row whose ray segments one box bounds (fast cast)

/// A body at one time sample, in a form ready for ray tests.
struct BodySample {
  bool sphere = false;
  double x = 0, y = 0, z = 0;  ///< centre (sphere) or footprint centre (box)
  double c = 1, s = 0;         ///< cos / sin of the box heading
};

/// Whether a ray that crosses the robot-top plane at (lx, ly) (robot frame) and the
/// floor at (floor_x, floor_y) (world) enters the robot's square |x|, |y| <= half
/// through a side: then q_in is where along the top -> floor segment (in [0, 1]) and
/// axis the side's axis (0: x, 1: y). Shared by the reference cast and the fast one, so
/// both take the same arithmetic.
inline bool SideHit(const BodySample& s, double lx, double ly, double floor_x, double floor_y,
                    double half, double* q_in, int* axis) {
  const double bx = floor_x - s.x, by = floor_y - s.y;
  const double fx = s.c * bx + s.s * by, fy = -s.s * bx + s.c * by;
  if ((lx < -half && fx < -half) || (lx > half && fx > half) || (ly < -half && fy < -half) ||
      (ly > half && fy > half)) {
    return false;
  }
  *q_in = 0.0;
  *axis = -1;
  double q_out = 1.0;
  const double p0[2] = {lx, ly}, dp[2] = {fx - lx, fy - ly};
  for (int a = 0; a < 2; ++a) {
    if (dp[a] == 0.0) {
      if (std::abs(p0[a]) > half) return false;
      continue;
    }
    double q0 = (-half - p0[a]) / dp[a], q1 = (half - p0[a]) / dp[a];
    if (q0 > q1) std::swap(q0, q1);
    if (q0 > *q_in) {
      *q_in = q0;
      *axis = a;
    }
    q_out = std::min(q_out, q1);
  }
  return *axis >= 0 && *q_in <= q_out;
}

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
  /// tops[] with the constants of PatternShape::Contains computed once (same values).
  struct FastShape {
    bool circle = false, rotated = false;
    double ox = 0, oy = 0;          ///< offset
    double hl = 0, hw = 0, r2 = 0;  ///< half length / width, circle radius squared
    double c = 1, s = 0;            ///< rotation
    cv::Vec4f color;                ///< colour, and 1 (the hit count)
  };
  std::array<std::vector<FastShape>, kNumRobots> fast_tops;
  cv::Vec4f top_color4, side_color4[2];  ///< as added per hit: colour, and 1
  double half = 0, height = 0, radius = 0;
  double zhi = 0;               ///< highest body point (robot top or ball top)
  bool reference_cast = false;  ///< test hook: cast with DrawRoiReference
  /// Row buffers of the fast cast, kept between frames (no per-frame allocation).
  struct Scratch {
    std::vector<cv::Vec4f> acc;
    std::vector<BodySample> at;
    std::vector<double> inv_dz, t_top, top_x, top_y, best;
    std::vector<char> ok;
    std::vector<cv::Vec4f> col;         ///< colour of the nearest hit, and 1
    std::vector<int> hit_lo, hit_hi;    ///< per corner row: first and last corner hit
    std::vector<int> span_lo, span_hi;  ///< per (sample, body) on the row: corners to test
  };
  mutable Scratch scratch;
  /// The last frame's pixels, reused when the caller has let go of that frame
  /// (a fresh 0.9 MB buffer a frame costs page faults).
  mutable cv::Mat spare;
  /// Per corner row and group of kGroup corners (columns aligned to kGroup): the
  /// box xmin, xmax, ymin, ymax holding the rays' segments from z = 0 to zhi,
  /// rounded outwards to float. Built once; it finds the spans before any ray
  /// of the row is set up.
  std::vector<float> group_box;
  int groups_per_row = 0;
  void BuildGroupBoxes();

  bool ProjectSafe(const Vec3& w, cv::Point2d* px) const;
  void BodyRoi(Body* b) const;
  BodySample SampleAt(const Body& b, double tau) const;
  void DrawRoi(const cv::Rect& roi, const std::vector<const Body*>& bodies, cv::Mat* out) const;
  void DrawRoiReference(const cv::Rect& roi, const std::vector<const Body*>& bodies,
                        cv::Mat* out) const;
  void CompositeReference(const cv::Rect& roi, const cv::Vec4f* acc, int mt, cv::Mat* out) const;
  void Composite(const cv::Rect& roi, const cv::Vec4f* acc, const int* hit_lo, const int* hit_hi,
                 int mt, cv::Mat* out) const;
  void CastBox(const BodySample& s, int kind, const float* rays, int i0, int i1) const;
  void CastSphere(const BodySample& s, const double o[3], const float* rays, int i0, int i1) const;
  int SampleTimes(const std::vector<const Body*>& bodies, std::vector<BodySample>* at) const;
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
  double q_in = 0.0;
  int axis = -1;
  if (!SideHit(s, lx, ly, rp.floor_x, rp.floor_y, half, &q_in, &axis)) return;
  const double t = rp.t_top + q_in * (rp.t_floor - rp.t_top);
  if (t >= *best_t) return;
  *best_t = t;
  *color = side_color * (axis == 0 ? 0.8f : 0.65f);
}

int Renderer::Impl::SampleTimes(const std::vector<const Body*>& bodies,
                                std::vector<BodySample>* at) const {
  // Time samples are stratified over the exposure, centred on the capture
  // tick; every body of the box is sampled at the same instants.
  int mt = 1;
  for (const Body* b : bodies) mt = std::max(mt, b->samples);
  const double e = cfg.imperfections.exposure_s;
  const size_t nb = bodies.size();
  at->resize(static_cast<size_t>(mt) * nb);
  for (int k = 0; k < mt; ++k) {
    const double tau = mt > 1 ? e * ((k + 0.5) / mt - 0.5) : 0.0;
    for (size_t i = 0; i < nb; ++i) (*at)[k * nb + i] = SampleAt(*bodies[i], tau);
  }
  return mt;
}

void Renderer::Impl::DrawRoiReference(const cv::Rect& roi, const std::vector<const Body*>& bodies,
                                      cv::Mat* out) const {
  // The straightforward cast, kept as the reference DrawRoi must equal byte for
  // byte (tests): every corner of the box against every body whose box holds it,
  // at every time sample. Samples sit on the pixel corners (shared by four
  // pixels, so about one ray per pixel per time sample); a pixel is the mean of
  // its four corners, i.e. 2 x 2 anti-aliasing centred on the pixel.
  std::vector<BodySample> at;
  const int mt = SampleTimes(bodies, &at);
  const size_t nb = bodies.size();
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
  CompositeReference(roi, acc.data(), mt, out);
}

void Renderer::Impl::CompositeReference(const cv::Rect& roi, const cv::Vec4f* acc, int mt,
                                        cv::Mat* out) const {
  const int gw = roi.width + 1;
  const float inv = 1.0f / static_cast<float>(4 * mt);
  for (int y = 0; y < roi.height; ++y) {
    const int v = roi.y + y;
    const cv::Vec3b* bg = sc->background.ptr<cv::Vec3b>(v);
    cv::Vec3b* dst = out->ptr<cv::Vec3b>(v);
    const float* g = sc->gain.empty() ? nullptr : sc->gain.ptr<float>(v);
    const cv::Vec4f* a0 = acc + static_cast<size_t>(y) * gw;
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

// CompositeReference on the pixels that can hold a hit only (a pixel with no
// hit corner keeps the background either way), the four channels of a pixel in
// one SSE register: the same single-precision operations per channel, so the
// same bytes.
void Renderer::Impl::Composite(const cv::Rect& roi, const cv::Vec4f* acc, const int* hit_lo,
                               const int* hit_hi, int mt, cv::Mat* out) const {
  const int gw = roi.width + 1;
  const float inv = 1.0f / static_cast<float>(4 * mt);
  for (int y = 0; y < roi.height; ++y) {
    // Pixel x reads corners x and x + 1 of corner rows y and y + 1.
    const int x0 = std::max(0, std::min(hit_lo[y], hit_lo[y + 1]) - 1);
    const int x1 = std::min(roi.width - 1, std::max(hit_hi[y], hit_hi[y + 1]));
    if (x0 > x1) continue;
    const int v = roi.y + y;
    const cv::Vec3b* bg = sc->background.ptr<cv::Vec3b>(v);
    cv::Vec3b* dst = out->ptr<cv::Vec3b>(v);
    const float* g = sc->gain.empty() ? nullptr : sc->gain.ptr<float>(v);
    const cv::Vec4f* a0 = acc + static_cast<size_t>(y) * gw;
    const cv::Vec4f* a1 = a0 + gw;
    for (int x = x0; x <= x1; ++x) {
      const int u = roi.x + x;
#if defined(__SSE2__)
      const __m128 s =
          _mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_loadu_ps(a0[x].val), _mm_loadu_ps(a0[x + 1].val)),
                                _mm_loadu_ps(a1[x].val)),
                     _mm_loadu_ps(a1[x + 1].val));
      const float hits = _mm_cvtss_f32(_mm_shuffle_ps(s, s, _MM_SHUFFLE(3, 3, 3, 3)));
      if (hits == 0.0f) continue;  // no body here: *out already holds the background
      const float gu = g ? g[u] : 1.0f;
      const float miss = 1.0f - hits * inv;
      const __m128 b = _mm_setr_ps(bg[u][0], bg[u][1], bg[u][2], 0.0f);
      const __m128 val =
          _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_mul_ps(_mm_set1_ps(gu), s), _mm_set1_ps(inv)),
                                _mm_mul_ps(_mm_set1_ps(miss), b)),
                     _mm_set1_ps(0.5f));
      const __m128 cl = _mm_min_ps(_mm_max_ps(val, _mm_setzero_ps()), _mm_set1_ps(255.0f));
      alignas(16) std::int32_t q[4];
      _mm_store_si128(reinterpret_cast<__m128i*>(q), _mm_cvttps_epi32(cl));
      for (int c = 0; c < 3; ++c) dst[u][c] = static_cast<std::uint8_t>(q[c]);
#else
      const cv::Vec4f s = a0[x] + a0[x + 1] + a1[x] + a1[x + 1];
      if (s[3] == 0.0f) continue;
      const float gu = g ? g[u] : 1.0f;
      const float miss = 1.0f - s[3] * inv;
      for (int c = 0; c < 3; ++c) {
        const float val = gu * s[c] * inv + miss * static_cast<float>(bg[u][c]) + 0.5f;
        dst[u][c] = static_cast<std::uint8_t>(std::clamp(val, 0.0f, 255.0f));
      }
#endif
    }
  }
}

namespace {

/// Slack of the group test, m: far above the rounding of the hit tests (1e-15 m),
/// far below a pixel (3 mm), so a skipped test is always a miss.
constexpr double kCullEps = 1e-6;

/// Can any ray segment inside the box g = [x0, x1] x [y0, y1] meet the square of
/// half side `half` of sample s (or, for a sphere, the disc of radius `half`)?
/// Separating axes: the world axes and the square's own two.
inline bool GroupMeets(const float* g, const BodySample& s, double half) {
  if (g[0] > g[1]) return false;  // no downward ray in the group
  const double hx = 0.5 * (static_cast<double>(g[1]) - g[0]),
               hy = 0.5 * (static_cast<double>(g[3]) - g[2]);
  if (!(hx < 1e9 && hy < 1e9)) return true;  // near-horizontal rays: no bound
  const double ax = 0.5 * (static_cast<double>(g[0]) + g[1]) - s.x,
               ay = 0.5 * (static_cast<double>(g[2]) + g[3]) - s.y;
  if (s.sphere) {
    const double ex = std::max(0.0, std::abs(ax) - hx), ey = std::max(0.0, std::abs(ay) - hy);
    return ex * ex + ey * ey <= (half + kCullEps) * (half + kCullEps);
  }
  const double ac = std::abs(s.c), as = std::abs(s.s);
  const double ext = half * (ac + as) + kCullEps;
  if (std::abs(ax) > hx + ext || std::abs(ay) > hy + ext) return false;
  if (std::abs(s.c * ax + s.s * ay) > half + ac * hx + as * hy + kCullEps) return false;
  return std::abs(-s.s * ax + s.c * ay) <= half + as * hx + ac * hy + kCullEps;
}

/// Float bounds that hold the double v: rounded down (lo) or up.
float FloorF(double v) {
  float f = static_cast<float>(v);
  if (static_cast<double>(f) > v) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}
float CeilF(double v) {
  float f = static_cast<float>(v);
  if (static_cast<double>(f) < v) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

}  // namespace

void Renderer::Impl::BuildGroupBoxes() {
  const int w1 = sc->geom.width + 1, h1 = sc->geom.height + 1;
  groups_per_row = (w1 + kGroup - 1) / kGroup;
  group_box.assign(static_cast<size_t>(h1) * groups_per_row * 4, 0.0f);
  const double o[3] = {sc->geom.c.x, sc->geom.c.y, sc->geom.c.z};
  for (int j = 0; j < h1; ++j) {
    for (int g = 0; g < groups_per_row; ++g) {
      double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
      for (int i = g * kGroup; i < std::min(w1, (g + 1) * kGroup); ++i) {
        const float* r = &sc->rays[(static_cast<size_t>(j) * w1 + i) * 3];
        const double d0 = r[0], d1 = r[1], d2 = r[2];
        if (!(d2 < 0.0)) continue;  // never tested
        // The crossings exactly as the cast computes them (the same doubles).
        const double inv_dz = 1.0 / d2;
        const double t_top = (height - o[2]) * inv_dz, t_floor = -o[2] * inv_dz;
        double ux = o[0] + t_top * d0, uy = o[1] + t_top * d1;
        if (zhi > height) {  // the ball is taller than the robots
          const double t = (zhi - o[2]) / d2;
          ux = o[0] + t * d0;
          uy = o[1] + t * d1;
        }
        const double fx = o[0] + t_floor * d0, fy = o[1] + t_floor * d1;
        x0 = std::min({x0, ux, fx});
        x1 = std::max({x1, ux, fx});
        y0 = std::min({y0, uy, fy});
        y1 = std::max({y1, uy, fy});
      }
      float* b = &group_box[(static_cast<size_t>(j) * groups_per_row + g) * 4];
      if (x0 > x1) {  // no downward ray: never meets
        b[0] = b[2] = 1.0f;
        b[1] = b[3] = -1.0f;
        continue;
      }
      b[0] = FloorF(x0);
      b[1] = CeilF(x1);
      b[2] = FloorF(y0);
      b[3] = CeilF(y1);
    }
  }
}

// Box sample s against corners [i0, i1] of the row (ray table row `rays`):
// Shade's box test, the same expressions in the same order (so the same bits);
// the floor crossing only where the top misses.
void Renderer::Impl::CastBox(const BodySample& s, int kind, const float* rays, int i0,
                             int i1) const {
  Scratch& w = scratch;
  const std::vector<FastShape>& shapes = fast_tops[static_cast<size_t>(kind)];
  const char* ok = w.ok.data();
  const double *inv_dz = w.inv_dz.data(), *t_top = w.t_top.data(), *top_x = w.top_x.data(),
               *top_y = w.top_y.data();
  double* best = w.best.data();
  cv::Vec4f* col = w.col.data();
  const double o[3] = {sc->geom.c.x, sc->geom.c.y, sc->geom.c.z};
  for (int i = i0; i <= i1; ++i) {
    if (!ok[i] || t_top[i] >= best[i]) continue;
    const double ax = top_x[i] - s.x, ay = top_y[i] - s.y;
    const double lx = s.c * ax + s.s * ay, ly = -s.s * ax + s.c * ay;
    if (std::abs(lx) <= half && std::abs(ly) <= half) {
      best[i] = t_top[i];
      col[i] = top_color4;
      for (const FastShape& p : shapes) {
        const double dx = lx - p.ox, dy = ly - p.oy;
        const bool in = p.circle    ? dx * dx + dy * dy <= p.r2
                        : p.rotated ? std::abs(p.c * dx + p.s * dy) <= p.hl &&
                                          std::abs(-p.s * dx + p.c * dy) <= p.hw
                                    : std::abs(dx) <= p.hl && std::abs(dy) <= p.hw;
        if (in) {
          col[i] = p.color;
          break;
        }
      }
      continue;
    }
    const double t_floor = -o[2] * inv_dz[i];
    const double floor_x = o[0] + t_floor * rays[3 * i], floor_y = o[1] + t_floor * rays[3 * i + 1];
    double q_in = 0.0;
    int axis = -1;
    if (!SideHit(s, lx, ly, floor_x, floor_y, half, &q_in, &axis)) continue;
    const double t = t_top[i] + q_in * (t_floor - t_top[i]);
    if (t >= best[i]) continue;
    best[i] = t;
    col[i] = side_color4[axis];
  }
}

// Sphere sample s against corners [i0, i1]: Shade's sphere test with its
// per-sample terms (o - centre, |o - centre|^2 - r^2) computed once.
void Renderer::Impl::CastSphere(const BodySample& s, const double o[3], const float* rays, int i0,
                                int i1) const {
  Scratch& w = scratch;
  const char* ok = w.ok.data();
  double* best = w.best.data();
  cv::Vec4f* col = w.col.data();
  const double ocx = o[0] - s.x, ocy = o[1] - s.y, ocz = o[2] - s.z;
  const double c = ocx * ocx + ocy * ocy + ocz * ocz - radius * radius;
  for (int i = i0; i <= i1; ++i) {
    if (!ok[i]) continue;
    const double d0 = rays[3 * i], d1 = rays[3 * i + 1], d2 = rays[3 * i + 2];
    const double dd = d0 * d0 + d1 * d1 + d2 * d2;
    const double b = ocx * d0 + ocy * d1 + ocz * d2;
    const double disc = b * b - dd * c;
    if (disc < 0) continue;
    const double t = (-b - std::sqrt(disc)) / dd;
    if (t <= 0 || t >= best[i]) continue;
    best[i] = t;
    const double nx = (ocx + t * d0) / radius, ny = (ocy + t * d1) / radius,
                 nz = (ocz + t * d2) / radius;
    constexpr double kLx = 0.2, kLy = 0.3, kLz = 0.932737905;  // as in Shade
    const double lambert = std::max(0.0, nx * kLx + ny * kLy + nz * kLz);
    const cv::Vec3f c3 = ball_color * static_cast<float>(0.35 + 0.65 * lambert);
    col[i] = cv::Vec4f(c3[0], c3[1], c3[2], 1.0f);
  }
}

void Renderer::Impl::DrawRoi(const cv::Rect& roi, const std::vector<const Body*>& bodies,
                             cv::Mat* out) const {
  // DrawRoiReference, bit for bit, row by row: per time sample each body is
  // tested only on the span of the row where a group of corners' ray segments
  // can meet it (a conservative world-space test on the precomputed group
  // boxes, so only misses are skipped), bodies in the same order, hits added in
  // the same order. Only corners of some span are set up.
  Scratch& w = scratch;
  const int mt = SampleTimes(bodies, &w.at);
  const size_t nb = bodies.size();
  const int gw = roi.width + 1, gh = roi.height + 1;
  w.acc.assign(static_cast<size_t>(gw) * gh, cv::Vec4f(0, 0, 0, 0));  // b, g, r, hits
  const auto n = static_cast<size_t>(gw);
  for (auto* v : {&w.inv_dz, &w.t_top, &w.top_x, &w.top_y, &w.best}) v->resize(n);
  w.ok.resize(n);
  w.col.resize(n);
  w.hit_lo.resize(static_cast<size_t>(gh));
  w.hit_hi.resize(static_cast<size_t>(gh));
  // Plain pointers: stores through char would otherwise make the compiler
  // reload every vector's data pointer.
  char* ok = w.ok.data();
  double *inv_dz = w.inv_dz.data(), *t_top = w.t_top.data(), *top_x = w.top_x.data(),
         *top_y = w.top_y.data();
  double* best = w.best.data();
  const cv::Vec4f* col = w.col.data();
  const int w1 = sc->geom.width + 1;
  // What the box reads of the ray table (3.7 MB), the group boxes and, for the
  // composite, the background and gain rows lie scattered over megabytes that
  // the rest of a tick evicts: ask for all of it at once rather than miss the
  // cache row after row.
  const auto prefetch = [](const void* p, size_t bytes) {
    const char* c = static_cast<const char*>(p);
    for (size_t b = 0; b < bytes; b += 64) __builtin_prefetch(c + b);
    __builtin_prefetch(c + bytes - 1);
  };
  for (int j = 0; j < gh; ++j) {
    const int v = roi.y + j;
    prefetch(&sc->rays[(static_cast<size_t>(v) * w1 + roi.x) * 3], n * 12);
    prefetch(&group_box[(static_cast<size_t>(v) * groups_per_row + roi.x / kGroup) * 4],
             (n / kGroup + 2) * 16);
    if (j == roi.height) break;  // corner row below the last pixel row
    prefetch(sc->background.ptr<cv::Vec3b>(v) + roi.x, n * 3);
    if (!sc->gain.empty()) prefetch(sc->gain.ptr<float>(v) + roi.x, n * 4);
  }
  const double o[3] = {sc->geom.c.x, sc->geom.c.y, sc->geom.c.z};
  std::array<int, kNumRobots + 1> lo{}, hi{};
  // Span of body b at sample k on the current row: [s0, s1] (empty: s0 > s1).
  w.span_lo.resize(static_cast<size_t>(mt) * nb);
  w.span_hi.resize(static_cast<size_t>(mt) * nb);
  int* s0 = w.span_lo.data();
  int* s1 = w.span_hi.data();
  for (int j = 0; j < gh; ++j) {
    const int cv_ = roi.y + j;
    int& hlo = w.hit_lo[static_cast<size_t>(j)];
    int& hhi = w.hit_hi[static_cast<size_t>(j)];
    hlo = gw;
    hhi = -1;
    // A corner belongs to a body's box if any pixel touching it does.
    bool any = false;
    for (size_t b = 0; b < nb; ++b) {
      const cv::Rect& r = bodies[b]->roi;
      const bool row_in = cv_ >= r.y && cv_ <= r.y + r.height;
      lo[b] = row_in ? std::max(0, r.x - roi.x) : 1;
      hi[b] = row_in ? std::min(gw - 1, r.x + r.width - roi.x) : 0;
      any = any || lo[b] <= hi[b];
    }
    if (!any) continue;
    const float* gbox = &group_box[static_cast<size_t>(cv_) * groups_per_row * 4];
    int rlo = gw, rhi = -1;
    for (int k = 0; k < mt; ++k) {
      for (size_t b = 0; b < nb; ++b) {
        int& a0 = s0[k * nb + b];
        int& a1 = s1[k * nb + b];
        a0 = 1;
        a1 = 0;
        if (lo[b] > hi[b]) continue;
        const BodySample& bs = w.at[k * nb + b];
        const double ext = bs.sphere ? radius : half;
        int ga = (roi.x + lo[b]) / kGroup, gb = (roi.x + hi[b]) / kGroup;
        while (ga <= gb && !GroupMeets(gbox + ga * 4, bs, ext)) ++ga;
        if (ga > gb) continue;
        while (gb > ga && !GroupMeets(gbox + gb * 4, bs, ext)) --gb;
        a0 = std::max(lo[b], ga * kGroup - roi.x);
        a1 = std::min(hi[b], gb * kGroup + kGroup - 1 - roi.x);
        rlo = std::min(rlo, a0);
        rhi = std::max(rhi, a1);
      }
    }
    if (rlo > rhi) continue;
    const float* rf = &sc->rays[(static_cast<size_t>(cv_) * w1 + roi.x) * 3];
    for (int i = rlo; i <= rhi; ++i) ok[i] = static_cast<char>(rf[3 * i + 2] < 0.0f);
    // The top-plane crossings of the corners any span holds (upward rays give
    // values never read).
    int c = rlo;
#if defined(__SSE2__)
    // Two corners at a time: the same double operations, one division for both.
    const __m128d v_top = _mm_set1_pd(height - o[2]);
    const __m128d v_ox = _mm_set1_pd(o[0]), v_oy = _mm_set1_pd(o[1]), v_one = _mm_set1_pd(1.0);
    for (; c < rhi; c += 2) {
      const float* r = rf + 3 * c;
      const __m128d inv = _mm_div_pd(v_one, _mm_setr_pd(r[2], r[5]));
      const __m128d tt = _mm_mul_pd(v_top, inv);
      _mm_storeu_pd(inv_dz + c, inv);
      _mm_storeu_pd(t_top + c, tt);
      _mm_storeu_pd(top_x + c, _mm_add_pd(v_ox, _mm_mul_pd(tt, _mm_setr_pd(r[0], r[3]))));
      _mm_storeu_pd(top_y + c, _mm_add_pd(v_oy, _mm_mul_pd(tt, _mm_setr_pd(r[1], r[4]))));
    }
#endif
    for (int i = c; i <= rhi; ++i) {
      const double d0 = rf[3 * i], d1 = rf[3 * i + 1], d2 = rf[3 * i + 2];
      inv_dz[i] = 1.0 / d2;
      t_top[i] = (height - o[2]) * inv_dz[i];
      top_x[i] = o[0] + t_top[i] * d0;
      top_y[i] = o[1] + t_top[i] * d1;
    }
    cv::Vec4f* a = &w.acc[static_cast<size_t>(j) * gw];
    for (int k = 0; k < mt; ++k) {
      const int* k0 = s0 + k * nb;
      const int* k1 = s1 + k * nb;
      int ulo = gw, uhi = -1;
      for (size_t b = 0; b < nb; ++b) {
        if (k0[b] > k1[b]) continue;
        ulo = std::min(ulo, k0[b]);
        uhi = std::max(uhi, k1[b]);
      }
      if (ulo > uhi) continue;
      std::fill(best + ulo, best + uhi + 1, 1e30);
      for (size_t b = 0; b < nb; ++b) {
        if (k0[b] > k1[b]) continue;
        const BodySample& bs = w.at[k * nb + b];
        if (bs.sphere) {
          CastSphere(bs, o, rf, k0[b], k1[b]);
        } else {
          CastBox(bs, bodies[b]->index, rf, k0[b], k1[b]);
        }
      }
      for (int i = ulo; i <= uhi; ++i) {
        if (best[i] < 1e30) {
          a[i] += col[i];  // colour and a hit count of 1
          hlo = std::min(hlo, i);
          hhi = std::max(hhi, i);
        }
      }
    }
  }
  Composite(roi, w.acc.data(), w.hit_lo.data(), w.hit_hi.data(), mt, out);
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
    for (const Impl::Painted& pt : m.tops[static_cast<size_t>(i)]) {
      // The terms PatternShape::Contains computes per call, computed the same way.
      const PatternShape& sh = pt.shape;
      Impl::FastShape f;
      f.circle = sh.kind == ShapeKind::kCircle;
      f.rotated = !f.circle && sh.rotation_deg != 0;
      f.ox = sh.offset.x;
      f.oy = sh.offset.y;
      f.hl = 0.5 * sh.length_m;
      f.hw = 0.5 * sh.width_m;
      f.r2 = f.hl * f.hl;
      const double a = DegToRad(sh.rotation_deg);
      f.c = std::cos(a);
      f.s = std::sin(a);
      f.color = cv::Vec4f(pt.color[0], pt.color[1], pt.color[2], 1.0f);
      m.fast_tops[static_cast<size_t>(i)].push_back(f);
    }
  }
  m.zhi = std::max(m.height, 2.0 * m.radius);
  const auto with_hit = [](const cv::Vec3f& c) { return cv::Vec4f(c[0], c[1], c[2], 1.0f); };
  m.top_color4 = with_hit(m.top_color);
  m.side_color4[0] = with_hit(m.side_color * 0.8f);  // faces across x, as Shade shades them
  m.side_color4[1] = with_hit(m.side_color * 0.65f);
  m.BuildGroupBoxes();
}

void Renderer::UseReferenceCast(bool on) { impl_->reference_cast = on; }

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
  } else {
    runs.emplace_back(0, static_cast<size_t>(w) * h * 3);
  }
  // The last frame's buffer when nobody else holds it any more, else a new one.
  if (m.spare.u && m.spare.u->refcount > 1) m.spare.release();
  m.spare.create(h, w, CV_8UC3);
  frame.bgr = m.spare;
  for (const auto& [r0, r1] : runs) {
    std::memcpy(frame.bgr.data + r0, m.sc->background.data + r0, r1 - r0);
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
    if (m.reference_cast) {
      m.DrawRoiReference(b.roi, near, &frame.bgr);
    } else {
      m.DrawRoi(b.roi, near, &frame.bgr);
    }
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
