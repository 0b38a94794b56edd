#pragma once
// Internal to sb::camera: the pinhole + radial distortion maths shared by the
// projection, the static-scene rasteriser and the per-pixel ray tables.

#include <array>

#include <opencv2/core.hpp>

#include "common/types.h"
#include "sim/camera/config.h"

namespace sb::camera::internal {

/// Camera pose and intrinsics in a form ready for arithmetic.
struct CameraGeometry {
  std::array<std::array<double, 3>, 3> r{};  ///< R_world_from_camera (columns = camera axes)
  Vec3 c;                                    ///< optical centre
  double f = 0;                              ///< focal length, pixels
  double cx = 0, cy = 0;                     ///< principal point, pixels (OpenCV convention)
  double k1 = 0, k2 = 0;                     ///< radial distortion
  int width = 0, height = 0;                 ///< image size

  /// Builds the geometry of `model` (assumed validated).
  static CameraGeometry From(const CameraModel& model);

  /// World point -> camera frame (x right, y down, z forward).
  Vec3 ToCamera(const Vec3& w) const;
  /// Camera-frame direction -> world-frame direction.
  Vec3 DirToWorld(const Vec3& d) const;
  /// Distortion factor 1 + k1 r^2 + k2 r^4 at squared undistorted radius r2.
  double Factor(double r2) const { return 1.0 + k1 * r2 + k2 * r2 * r2; }
  /// Undistorted normalised coordinates -> pixel.
  cv::Point2d NormToPixel(double x, double y) const;
  /// Pixel -> undistorted normalised coordinates (inverts the radial model by Newton).
  cv::Point2d PixelToNorm(double u, double v) const;
  /// True when the model has distortion.
  bool distorted() const { return k1 != 0.0 || k2 != 0.0; }
};

/// Undistorted radius r with r (1 + k1 r^2 + k2 r^4) = rd (Newton, to
/// machine precision); -1 when no root is found.
double UndistortRadius(double rd, double k1, double k2);

/// True when the distortion stays monotonic (slope > 0) from the centre out
/// to distorted radius rd_max, so every pixel has exactly one undistorted point.
bool DistortionMonotonic(double rd_max, double k1, double k2);

/// Rasterises the static scene with OSMesa (in the soccerbench-scene child process,
/// sim/camera/gl_client.h) into an undistorted pinhole image
/// of size `size` with focal `f` and principal point (cx, cy) (pixels,
/// OpenCV convention), supersampled `ss` times and box-filtered down. BGR.
cv::Mat RenderStaticScene(const CameraConfig& config, const CameraGeometry& geom, cv::Size size,
                          double f, double cx, double cy, int ss);

}  // namespace sb::camera::internal
