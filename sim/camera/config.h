#pragma once
// The camera's configuration and frames as plain data, and the projection
// helpers that need no renderer: built with or without OSMesa, so configs can be
// read, validated and recorded by a build without the camera.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "common/field.h"
#include "common/pattern.h"
#include "common/tile_mask.h"
#include "common/types.h"

namespace sb::camera {

/// Pinhole camera with radial distortion. Base orientation looks straight down
/// with image u along world +x and image v along world -y; then roll about the
/// optical axis, tilt about world x (positive tilts the view towards +y), yaw
/// about world z: R_world_from_camera = Rz(yaw) * Rx(tilt) * R0 * Rz(roll).
struct CameraModel {
  int width_px = 640;        ///< image width
  int height_px = 480;       ///< image height
  Vec3 position{0, 0, 2.0};  ///< optical centre, metres (world frame)
  double tilt_deg = 0;       ///< pitch about world x
  double roll_deg = 0;       ///< roll about the optical axis
  double yaw_deg = 0;        ///< yaw about world z
  double fov_y_deg = 40.0;   ///< vertical field of view (undistorted pinhole); 40 fits
                             ///< field + goals + walls + ~5 cm margin from 2 m
  double k1 = 0;             ///< radial distortion: x_d = x (1 + k1 r^2 + k2 r^4)
  double k2 = 0;             ///< radial distortion, r^4 term
};

/// Sensor and optics imperfections; every one is optional (0 disables it).
struct Imperfections {
  double noise_sigma = 2.0;        ///< Gaussian pixel noise, std dev in 8-bit levels
  double vignetting = 0.25;        ///< gain loss at the image corners: g = 1 - v (r/r_corner)^2
  double lighting_gradient = 0.0;  ///< uneven lighting: gain *= 1 + g (u - cx) / cx
  double light_gain = 1.0;         ///< overall light level: gain *= this (0.5: half the light)
  double flicker = 0.02;           ///< per-frame global gain, std dev (gain = 1 + flicker N(0,1))
  double exposure_s = 0.010;       ///< motion blur: exposure centred on the capture tick
  double drop_rate = 0;            ///< probability that a frame is dropped
  int max_blur_samples = 16;       ///< cap on time samples per pixel for motion blur
};

/// A colour class's painted colour.
struct ClassColor {
  std::string name;  ///< colour-class name, as patterns and the vision's classes use it
  cv::Vec3b bgr;     ///< painted colour, BGR
  /// Exact equality.
  bool operator==(const ClassColor&) const = default;
};

/// The painted colours of the default classes (docs/paper-notes.md, conventions): ball orange, the
/// team colours, the ID colours red, green, magenta, and cyan, pink, sky_blue, light_green for
/// other patterns.
std::vector<ClassColor> DefaultClassColors();

/// Colours, BGR (OpenCV order). Defaults: docs/paper-notes.md, conventions.
struct Palette {
  cv::Vec3b field{0, 0, 0};           ///< pitch floor (black)
  cv::Vec3b line{255, 255, 255};      ///< painted lines (white)
  cv::Vec3b wall{45, 45, 45};         ///< wall and goal sides
  cv::Vec3b wall_top{200, 200, 200};  ///< top edge of the walls
  cv::Vec3b surround{90, 90, 90};     ///< floor outside the walls
  cv::Vec3b robot_top{0, 0, 0};       ///< top of the robot (black)
  cv::Vec3b robot_side{60, 60, 60};   ///< sides of the robot body
  /// Painted colour of each colour class ("ball" paints the ball, "yellow" and
  /// "blue" the team shapes, the rest ID shapes).
  std::vector<ClassColor> classes = DefaultClassColors();
  /// The colour of class `name`, or null.
  const cv::Vec3b* Find(const std::string& name) const;
};

/// Everything constant about one camera.
struct CameraConfig {
  CameraModel model;            ///< optics and pose
  Imperfections imperfections;  ///< noise, vignetting, flicker, blur, drops
  Palette palette;              ///< colours
  FieldGeometry field;          ///< pitch to draw
  RobotParams robot;            ///< robot footprint (the physics' size)
  BallParams ball;              ///< ball radius
  /// Robot-top patterns of the yellow and blue team (index TeamColor): what the
  /// tops show, and the robots' height. Their footprint and ball must be `robot`'s
  /// and `ball`'s.
  std::array<RobotPattern, 2> patterns{};
  /// Throws std::invalid_argument naming the first bad field (e.g. "model.fov_y_deg",
  /// "patterns.blue.ids.1[0].color").
  void Validate() const;
};

/// One captured image.
struct Frame {
  cv::Mat bgr;                    ///< CV_8UC3 image; empty when dropped
  std::int64_t capture_tick = 0;  ///< tick of the WorldState it shows
  bool dropped = false;           ///< true: the frame never arrived (bgr is empty)
  TileMask valid;                 ///< tiles of bgr that were rendered (empty: all of it)
};

/// A landmark with its exact pixel: world (x, y, z) metres, pixel (u, v).
struct CalibrationPoint {
  double u = 0, v = 0;         ///< pixel, OpenCV convention
  double x = 0, y = 0, z = 0;  ///< world, metres
};

/// The world points CalibrationTargets() projects (all of them, visible or not): the
/// calibration targets of FieldLandmarks(), in its order.
std::vector<Vec3> LandmarkPoints(const FieldGeometry& field);

/// Pixel of a world point under `model` (the Renderer's projection, free
/// function for tools). Throws std::invalid_argument behind the camera.
cv::Point2d ProjectPoint(const CameraModel& model, const Vec3& world);

}  // namespace sb::camera
