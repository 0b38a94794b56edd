#pragma once
// The simulated overhead camera. The static pitch (floor, lines, 3-D walls and
// goals) is rasterised once per Renderer with OSMesa and cached, already
// distorted and vignetted; every frame the moving bodies (robots, ball) are
// ray cast through the exact per-pixel camera rays into the cached picture,
// with motion blur over the exposure, then flicker and noise are applied.
// See docs/notes/camera.md for the model and the measured costs.

#include <cstdint>
#include <memory>
#include <vector>

#include <opencv2/core.hpp>

#include "common/field.h"
#include "common/types.h"
#include "common/world_state.h"
#include "sim/camera/config.h"

namespace sb::camera {

/// Off-screen renderer. One OSMesa context per object (used while the static
/// scene is built in the constructor). Not thread-safe; use one per thread.
class Renderer {
 public:
  /// Validates the config, rasterises the static scene with OSMesa and
  /// precomputes rays, gain map and noise bank. Throws std::invalid_argument
  /// on a bad config, std::runtime_error when OSMesa fails.
  Renderer(const CameraConfig& config, std::uint64_t seed);
  /// Releases the caches.
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;
  /// Moves the caches.
  Renderer(Renderer&&) noexcept;
  /// Moves the caches.
  Renderer& operator=(Renderer&&) noexcept;

  /// Renders `state` (state.tick is the capture tick). Deterministic in
  /// (seed, state): same inputs give identical bytes. Throws
  /// std::invalid_argument on a non-finite pose or ball.
  Frame Render(const WorldState& state);
  /// Exact pixel (OpenCV convention: pixel centres at integers) of a world
  /// point, same projection and distortion as the image. Throws
  /// std::invalid_argument for a point at or behind the camera plane.
  cv::Point2d Project(const Vec3& world) const;
  /// The configuration (validated).
  const CameraConfig& config() const;
  /// The seed the imperfections are drawn from.
  std::uint64_t seed() const;
  /// The cached static scene (distorted, vignetted, no noise or flicker).
  const cv::Mat& background() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Field landmarks (line intersections, goal-area corners, corner-triangle
/// vertices at floor and wall-top height, goal posts, centre-circle points)
/// that fall inside the image, with their exact pixels.
std::vector<CalibrationPoint> CalibrationTargets(const Renderer& renderer);

}  // namespace sb::camera
