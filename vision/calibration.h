#pragma once
// Image -> world calibration (section 2.1, step 4). Three models fitted from
// point pairs (u, v) <-> (x, y, z): the paper's bilinear least-squares map
// (eq. (2) of section 2), a floor homography, and a full pinhole camera with
// radial distortion. Only the camera model knows the camera's position, so only
// it maps an object at its own height exactly (no parallax error).

#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "common/choice.h"
#include "common/types.h"

namespace sb::vision {

/// One calibration correspondence: pixel (u, v) sees world point (x, y, z), metres.
struct PointPair {
  double u = 0;  ///< pixel column (OpenCV convention: pixel centres at integers)
  double v = 0;  ///< pixel row
  double x = 0;  ///< world x, metres
  double y = 0;  ///< world y, metres
  double z = 0;  ///< height above the floor, metres
};

/// The image -> world model.
enum class CalibModel { kBilinear, kHomography, kCamera };

/// Everything a fitted calibration consists of (for serialisation). Only the
/// fields of `model` are meaningful.
struct CalibrationParams {
  CalibModel model = CalibModel::kHomography;  ///< which model
  cv::Size image_size{640, 480};               ///< image the model was fitted on
  double rms_mm = 0;                           ///< residual RMS on the fitting points
  int num_points = 0;                          ///< how many points were fitted
  std::vector<double> bilinear_a;              ///< x = a0 + a1 u + a2 v + a3 uv
  std::vector<double> bilinear_b;              ///< y = b0 + b1 u + b2 v + b3 uv
  std::vector<double> homography;              ///< 3x3 row-major, image -> floor (x, y)
  std::vector<double> camera_matrix;           ///< fx, fy, cx, cy
  std::vector<double> distortion;              ///< k1, k2 (radial)
  std::vector<double> rvec;                    ///< world -> camera rotation (Rodrigues)
  std::vector<double> tvec;                    ///< world -> camera translation, metres
};

/// A fitted image <-> world map (value type).
class Calibration {
 public:
  /// An identity-like placeholder (homography = identity); use Fit or FromParams.
  Calibration();

  /// Least-squares fit of `model` to `pts`. Bilinear and homography use the
  /// floor points (z == 0) when there are at least 4 of them, otherwise all
  /// points; the camera model uses every point with its height. Throws
  /// std::invalid_argument on too few points, NaN, or a degenerate fit.
  static Calibration Fit(const std::vector<PointPair>& pts, CalibModel model, cv::Size image_size);

  /// Rebuilds a calibration from saved parameters; throws std::invalid_argument
  /// naming the bad field.
  static Calibration FromParams(const CalibrationParams& params);

  /// World position (x, y) of an object point at height `height_m` seen at
  /// pixel `px`. Bilinear and homography ignore the height (floor maps).
  Vec2 ImageToWorld(const cv::Point2d& px, double height_m) const;

  /// Pixel where world point p is seen (bilinear/homography: its floor point).
  cv::Point2d WorldToImage(const Vec3& p) const;

  /// Residual RMS of the fitting points, in mm on the floor/object plane.
  double rms_mm() const { return params_.rms_mm; }
  /// Which model this is.
  CalibModel model() const { return params_.model; }
  /// Image size the model was fitted on.
  cv::Size image_size() const { return params_.image_size; }
  /// True when ImageToWorld honours the object height (camera model only).
  bool handles_height() const { return params_.model == CalibModel::kCamera; }
  /// The parameters (for saving).
  const CalibrationParams& params() const { return params_; }

  /// RMS (mm) of ImageToWorld against any set of points (e.g. held-out ones).
  double RmsMm(const std::vector<PointPair>& pts) const;

 private:
  void Prepare();  // derived matrices from params_

  CalibrationParams params_;
  cv::Matx33d h_, h_inv_;    // homography and its inverse
  cv::Matx33d k_, r_, r_t_;  // camera matrix, rotation, its transpose
  cv::Vec3d t_, centre_;     // translation, camera centre in world
  cv::Vec4d dist_;           // k1, k2, p1=0, p2=0
};

}  // namespace sb::vision

/// Names of the calibration models ("bilinear", "homography", "camera").
template <>
struct sb::ChoiceTable<sb::vision::CalibModel> {
  static constexpr std::array<std::pair<vision::CalibModel, const char*>, 3> kNames{
      {{vision::CalibModel::kBilinear, "bilinear"},
       {vision::CalibModel::kHomography, "homography"},
       {vision::CalibModel::kCamera, "camera"}}};
};
