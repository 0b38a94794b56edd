#include "vision/calibration.h"

#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sb::vision {
namespace {

bool Finite(const PointPair& p) {
  return std::isfinite(p.u) && std::isfinite(p.v) && std::isfinite(p.x) && std::isfinite(p.y) &&
         std::isfinite(p.z);
}

// The points a floor model (bilinear, homography) is fitted on: those at z == 0,
// or all of them when fewer than 4 lie on the floor.
std::vector<PointPair> FloorPoints(const std::vector<PointPair>& pts) {
  std::vector<PointPair> floor;
  for (const PointPair& p : pts) {
    if (std::abs(p.z) < 1e-9) floor.push_back(p);
  }
  return floor.size() >= 4 ? floor : pts;
}

void RequireSize(const std::vector<double>& v, std::size_t n, const char* name) {
  if (v.size() != n) {
    throw std::invalid_argument(std::string("calibration: ") + name + " needs " +
                                std::to_string(n) + " values, got " + std::to_string(v.size()));
  }
  for (double x : v) {
    if (!std::isfinite(x))
      throw std::invalid_argument(std::string("calibration: ") + name + " is not finite");
  }
}

// Pinhole projection with radial distortion (OpenCV's model, p1 = p2 = k3 = 0).
cv::Point2d ProjectCamera(const cv::Matx33d& k, const cv::Matx33d& r, const cv::Vec3d& t,
                          const cv::Vec4d& dist, const cv::Vec3d& p) {
  const cv::Vec3d c = r * p + t;
  const double x = c[0] / c[2], y = c[1] / c[2];
  const double r2 = x * x + y * y;
  const double f = 1.0 + dist[0] * r2 + dist[1] * r2 * r2;
  return {k(0, 0) * x * f + k(0, 2), k(1, 1) * y * f + k(1, 2)};
}

// Reprojection RMS in pixels of a camera candidate.
double ReprojectionRms(const std::vector<PointPair>& pts, const cv::Matx33d& k,
                       const cv::Vec3d& rvec, const cv::Vec3d& t, const cv::Vec4d& dist) {
  cv::Matx33d r;
  cv::Rodrigues(rvec, r);
  double sum = 0;
  for (const PointPair& p : pts) {
    const cv::Point2d q = ProjectCamera(k, r, t, dist, {p.x, p.y, p.z});
    sum += (q.x - p.u) * (q.x - p.u) + (q.y - p.v) * (q.y - p.v);
  }
  return std::sqrt(sum / static_cast<double>(pts.size()));
}

// Throws unless the 2-D points of `get` span a plane: the smaller principal
// spread must be at least 1e-6 of the larger (not collinear, not all one point).
template <typename Get>
void RequireSpread(const std::vector<PointPair>& pts, Get get, const char* what) {
  if (pts.size() < 3) return;  // each model's own minimum names this case
  cv::Point2d mean(0, 0);
  for (const PointPair& p : pts) mean += get(p);
  mean *= 1.0 / static_cast<double>(pts.size());
  double sxx = 0, syy = 0, sxy = 0;
  for (const PointPair& p : pts) {
    const cv::Point2d d = get(p) - mean;
    sxx += d.x * d.x, syy += d.y * d.y, sxy += d.x * d.y;
  }
  // Eigenvalues of the 2x2 scatter matrix.
  const double tr = sxx + syy, det = sxx * syy - sxy * sxy;
  const double disc = std::sqrt(std::max(0.0, 0.25 * tr * tr - det));
  const double big = 0.5 * tr + disc, small = 0.5 * tr - disc;
  if (!(big > 0) || small <= 1e-12 * big) {
    throw std::invalid_argument(std::string("calibration: the ") + what +
                                " are collinear or coincide: they do not span the pitch");
  }
}

}  // namespace

Calibration::Calibration() {
  params_.homography = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  Prepare();
}

Calibration Calibration::Fit(const std::vector<PointPair>& pts, CalibModel model,
                             cv::Size image_size) {
  if (image_size.width <= 0 || image_size.height <= 0) {
    throw std::invalid_argument("calibration: image size must be positive");
  }
  for (const PointPair& p : pts) {
    if (!Finite(p)) throw std::invalid_argument("calibration: a point pair is not finite");
  }
  // Every model maps a plane: points on one line (in the image or on the floor)
  // cannot fix it, whatever a solver returns for them.
  RequireSpread(
      pts, [](const PointPair& p) { return cv::Point2d(p.u, p.v); }, "pixels");
  RequireSpread(
      pts, [](const PointPair& p) { return cv::Point2d(p.x, p.y); }, "world points");
  CalibrationParams cp;
  cp.model = model;
  cp.image_size = image_size;
  std::vector<PointPair> used;

  if (model == CalibModel::kBilinear) {
    // Eq. (2) of section 2: x = a0 + a1 u + a2 v + a3 uv, y likewise, least squares.
    used = FloorPoints(pts);
    if (used.size() < 4) throw std::invalid_argument("calibration: bilinear needs >= 4 points");
    cv::Mat a(static_cast<int>(used.size()), 4, CV_64F), bx(a.rows, 1, CV_64F),
        by(a.rows, 1, CV_64F);
    for (int i = 0; i < a.rows; ++i) {
      const PointPair& p = used[i];
      a.at<double>(i, 0) = 1;
      a.at<double>(i, 1) = p.u;
      a.at<double>(i, 2) = p.v;
      a.at<double>(i, 3) = p.u * p.v;
      bx.at<double>(i) = p.x;
      by.at<double>(i) = p.y;
    }
    // cv::solve with DECOMP_SVD always succeeds (it returns a least-norm solution),
    // so the degeneracy is checked on the singular values of the column-scaled
    // design matrix: collinear or repeated points leave a coefficient undetermined.
    cv::Mat scaled = a.clone();
    for (int c = 0; c < 4; ++c) {
      const double n = cv::norm(scaled.col(c));
      if (n > 0) scaled.col(c) /= n;
    }
    cv::Mat w;
    cv::SVD::compute(scaled, w, cv::SVD::NO_UV);
    int rank = 0;
    for (int k = 0; k < w.rows; ++k) rank += w.at<double>(k) > 1e-9 * w.at<double>(0) ? 1 : 0;
    if (rank < 4) {
      throw std::invalid_argument("calibration: bilinear fit is degenerate: the points determine " +
                                  std::to_string(rank) +
                                  " of the 4 coefficients (collinear or repeated points?)");
    }
    cv::Mat ca, cb;
    cv::solve(a, bx, ca, cv::DECOMP_SVD);
    cv::solve(a, by, cb, cv::DECOMP_SVD);
    cp.bilinear_a.assign(ca.begin<double>(), ca.end<double>());
    cp.bilinear_b.assign(cb.begin<double>(), cb.end<double>());
  } else if (model == CalibModel::kHomography) {
    used = FloorPoints(pts);
    if (used.size() < 4) throw std::invalid_argument("calibration: homography needs >= 4 points");
    std::vector<cv::Point2d> src, dst;
    for (const PointPair& p : used) {
      src.emplace_back(p.u, p.v);
      dst.emplace_back(p.x, p.y);
    }
    const cv::Mat h = cv::findHomography(src, dst, 0);  // all points, least squares + LM
    if (h.empty()) throw std::invalid_argument("calibration: homography fit is degenerate");
    cp.homography.assign(h.begin<double>(), h.end<double>());
  } else {
    used = pts;
    if (used.size() < 6) throw std::invalid_argument("calibration: camera model needs >= 6 points");
    std::vector<cv::Point3f> obj;
    std::vector<cv::Point2f> img;
    for (const PointPair& p : used) {
      obj.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z));
      img.emplace_back(static_cast<float>(p.u), static_cast<float>(p.v));
    }
    // One view of a (mostly) planar target does not pin the focal length down
    // for calibrateCamera's own initialisation, so scan f with solvePnP and
    // start the full refinement from the best candidate. The principal point
    // stays at the image centre (one view cannot separate it from tilt).
    const double cx = 0.5 * (image_size.width - 1), cy = 0.5 * (image_size.height - 1);
    double best_rms = 1e300, best_f = image_size.width;
    cv::Vec3d best_r, best_t;
    for (int i = 0; i <= 48; ++i) {
      const double f = image_size.width * 0.3 * std::pow(20.0, i / 48.0);
      const cv::Matx33d k(f, 0, cx, 0, f, cy, 0, 0, 1);
      cv::Vec3d rv, tv;
      try {
        if (!cv::solvePnP(obj, img, k, cv::noArray(), rv, tv, false, cv::SOLVEPNP_ITERATIVE)) {
          continue;
        }
      } catch (const cv::Exception&) {
        continue;  // degenerate configuration for this f
      }
      const double e = ReprojectionRms(used, k, rv, tv, cv::Vec4d(0, 0, 0, 0));
      if (std::isfinite(e) && e < best_rms) {
        best_rms = e;
        best_f = f;
        best_r = rv;
        best_t = tv;
      }
    }
    if (best_rms > 1e299) throw std::invalid_argument("calibration: camera pose fit failed");
    cv::Mat k = (cv::Mat_<double>(3, 3) << best_f, 0, cx, 0, best_f, cy, 0, 0, 1);
    cv::Mat dist = cv::Mat::zeros(5, 1, CV_64F);
    std::vector<cv::Mat> rvecs{cv::Mat(best_r)}, tvecs{cv::Mat(best_t)};
    int flags = cv::CALIB_USE_INTRINSIC_GUESS | cv::CALIB_FIX_PRINCIPAL_POINT |
                cv::CALIB_FIX_ASPECT_RATIO | cv::CALIB_ZERO_TANGENT_DIST | cv::CALIB_FIX_K3;
    if (used.size() < 12) flags |= cv::CALIB_FIX_K2;
    cv::calibrateCamera(
        std::vector<std::vector<cv::Point3f>>{obj}, std::vector<std::vector<cv::Point2f>>{img},
        image_size, k, dist, rvecs, tvecs, flags,
        cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 200, 1e-12));
    cp.camera_matrix = {k.at<double>(0, 0), k.at<double>(1, 1), k.at<double>(0, 2),
                        k.at<double>(1, 2)};
    cp.distortion = {dist.at<double>(0), dist.at<double>(1)};
    cp.rvec.assign(rvecs[0].begin<double>(), rvecs[0].end<double>());
    cp.tvec.assign(tvecs[0].begin<double>(), tvecs[0].end<double>());
  }
  Calibration c = FromParams(cp);
  c.params_.num_points = static_cast<int>(used.size());
  c.params_.rms_mm = c.RmsMm(used);
  return c;
}

Calibration Calibration::FromParams(const CalibrationParams& params) {
  if (params.image_size.width <= 0 || params.image_size.height <= 0) {
    throw std::invalid_argument("calibration: image_size must be positive");
  }
  switch (params.model) {
    case CalibModel::kBilinear:
      RequireSize(params.bilinear_a, 4, "bilinear a");
      RequireSize(params.bilinear_b, 4, "bilinear b");
      break;
    case CalibModel::kHomography:
      RequireSize(params.homography, 9, "homography");
      break;
    case CalibModel::kCamera:
      RequireSize(params.camera_matrix, 4, "camera_matrix");
      RequireSize(params.distortion, 2, "distortion");
      RequireSize(params.rvec, 3, "rvec");
      RequireSize(params.tvec, 3, "tvec");
      if (params.camera_matrix[0] <= 0 || params.camera_matrix[1] <= 0) {
        throw std::invalid_argument("calibration: camera_matrix focal lengths must be positive");
      }
      break;
  }
  Calibration c;
  c.params_ = params;
  c.Prepare();
  if (params.model == CalibModel::kHomography && std::abs(cv::determinant(c.h_)) < 1e-300) {
    throw std::invalid_argument("calibration: homography is singular");
  }
  return c;
}

void Calibration::Prepare() {
  const CalibrationParams& p = params_;
  if (p.homography.size() == 9) {
    h_ = cv::Matx33d(p.homography.data());
    h_inv_ = h_.inv();
  }
  if (p.model == CalibModel::kCamera) {
    k_ = cv::Matx33d(p.camera_matrix[0], 0, p.camera_matrix[2], 0, p.camera_matrix[1],
                     p.camera_matrix[3], 0, 0, 1);
    cv::Rodrigues(cv::Vec3d(p.rvec[0], p.rvec[1], p.rvec[2]), r_);
    r_t_ = r_.t();
    t_ = cv::Vec3d(p.tvec[0], p.tvec[1], p.tvec[2]);
    centre_ = -(r_t_ * t_);
    dist_ = cv::Vec4d(p.distortion[0], p.distortion[1], 0, 0);
  }
}

Vec2 Calibration::ImageToWorld(const cv::Point2d& px, double height_m) const {
  const CalibrationParams& p = params_;
  switch (p.model) {
    case CalibModel::kBilinear: {
      const double uv = px.x * px.y;
      const auto& a = p.bilinear_a;
      const auto& b = p.bilinear_b;
      return {a[0] + a[1] * px.x + a[2] * px.y + a[3] * uv,
              b[0] + b[1] * px.x + b[2] * px.y + b[3] * uv};
    }
    case CalibModel::kHomography: {
      const cv::Vec3d w = h_ * cv::Vec3d(px.x, px.y, 1.0);
      return {w[0] / w[2], w[1] / w[2]};
    }
    case CalibModel::kCamera: {
      // Undistort (fixed-point inverse of the radial polynomial), then cut the
      // viewing ray with the plane z = height_m.
      const double xd = (px.x - k_(0, 2)) / k_(0, 0), yd = (px.y - k_(1, 2)) / k_(1, 1);
      double x = xd, y = yd;
      for (int i = 0; i < 30; ++i) {
        const double r2 = x * x + y * y;
        const double f = 1.0 + dist_[0] * r2 + dist_[1] * r2 * r2;
        const double nx = xd / f, ny = yd / f;
        const double change = std::abs(nx - x) + std::abs(ny - y);
        x = nx;
        y = ny;
        if (change < 1e-14) break;
      }
      const cv::Vec3d d = r_t_ * cv::Vec3d(x, y, 1.0);
      // Rays at or above the horizon never reach the plane: clamp to a far point
      // rather than return inf/NaN (no overhead camera sees such pixels).
      const double dz = std::min(d[2], -1e-9);
      const double s = (height_m - centre_[2]) / dz;
      return {centre_[0] + s * d[0], centre_[1] + s * d[1]};
    }
  }
  return {};
}

cv::Point2d Calibration::WorldToImage(const Vec3& w) const {
  const CalibrationParams& p = params_;
  switch (p.model) {
    case CalibModel::kBilinear: {
      // Invert the bilinear map by Newton's method, starting at the image centre.
      const auto& a = p.bilinear_a;
      const auto& b = p.bilinear_b;
      double u = 0.5 * p.image_size.width, v = 0.5 * p.image_size.height;
      for (int i = 0; i < 30; ++i) {
        const double fx = a[0] + a[1] * u + a[2] * v + a[3] * u * v - w.x;
        const double fy = b[0] + b[1] * u + b[2] * v + b[3] * u * v - w.y;
        const double j00 = a[1] + a[3] * v, j01 = a[2] + a[3] * u;
        const double j10 = b[1] + b[3] * v, j11 = b[2] + b[3] * u;
        const double det = j00 * j11 - j01 * j10;
        if (std::abs(det) < 1e-300) break;
        const double du = (j11 * fx - j01 * fy) / det, dv = (-j10 * fx + j00 * fy) / det;
        u -= du;
        v -= dv;
        if (std::abs(du) + std::abs(dv) < 1e-10) break;
      }
      return {u, v};
    }
    case CalibModel::kHomography: {
      const cv::Vec3d q = h_inv_ * cv::Vec3d(w.x, w.y, 1.0);
      return {q[0] / q[2], q[1] / q[2]};
    }
    case CalibModel::kCamera:
      return ProjectCamera(k_, r_, t_, dist_, {w.x, w.y, w.z});
  }
  return {};
}

double Calibration::RmsMm(const std::vector<PointPair>& pts) const {
  if (pts.empty()) return 0;
  double sum = 0;
  for (const PointPair& p : pts) {
    const Vec2 w = ImageToWorld({p.u, p.v}, p.z);
    sum += (w.x - p.x) * (w.x - p.x) + (w.y - p.y) * (w.y - p.y);
  }
  return 1e3 * std::sqrt(sum / static_cast<double>(pts.size()));
}

}  // namespace sb::vision
