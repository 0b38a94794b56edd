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

/// What a camera configuration fixes for every frame and every seed: the static
/// pitch picture (OSMesa, distorted, vignetted), the per-pixel ray table, the gain
/// map and the noise bank. Immutable once built, so one copy serves any number of
/// renderers on any number of threads without a lock.
class StaticScene;

/// Hash of the configuration fields a StaticScene depends on (model, palette,
/// field, vignetting, lighting gradient, noise sigma): equal keys, same scene.
std::uint64_t StaticSceneKey(const CameraConfig& config);

/// Validates the config and builds its static scene (std::invalid_argument on a
/// bad config, std::runtime_error when OSMesa fails).
std::shared_ptr<const StaticScene> BuildStaticScene(const CameraConfig& config);

/// Off-screen renderer. Holds a shared, read-only StaticScene and its own seed.
/// Not thread-safe; use one per thread (they may share one StaticScene).
class Renderer {
 public:
  /// Validates the config, rasterises the static scene with OSMesa and
  /// precomputes rays, gain map and noise bank. Throws std::invalid_argument
  /// on a bad config, std::runtime_error when OSMesa fails.
  Renderer(const CameraConfig& config, std::uint64_t seed);
  /// Same, on a static scene built before (BuildStaticScene) for a config with the
  /// same StaticSceneKey (else std::invalid_argument): no GL, no per-renderer tables.
  Renderer(const CameraConfig& config, std::uint64_t seed,
           std::shared_ptr<const StaticScene> scene);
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
  /// Renders only the 8 x 8 tiles meeting `windows` and the whole pixel box of
  /// every body that reaches them (so a blob seeded in a window is complete);
  /// frame.valid marks them, other pixels are unspecified. Every valid pixel is
  /// bit-identical to the same pixel of Render(state): noise and flicker are keyed
  /// by (seed, tick, pixel), never by what else was drawn.
  Frame RenderWindows(const WorldState& state, const std::vector<cv::Rect>& windows);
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
  /// Test hook: cast the bodies with the straightforward per-corner reference
  /// (every corner of a body's box, every body, every time sample), which the
  /// fast cast must equal byte for byte. Slower; no other use.
  void UseReferenceCast(bool on);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Field landmarks (line intersections, goal-area corners, corner-triangle
/// vertices at floor and wall-top height, goal posts, centre-circle points)
/// that fall inside the image, with their exact pixels.
std::vector<CalibrationPoint> CalibrationTargets(const Renderer& renderer);

}  // namespace sb::camera
