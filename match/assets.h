#pragma once
// What vision mode derives from the camera and vision configs alone: the static
// pitch picture, the calibration fit and the colour table. A bench builds them
// once per configuration and hands the same read-only objects to every match and
// worker thread; only the lookup locks (at match setup), never a frame.

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>

#include "vision/calibration.h"
#include "vision/colors.h"

namespace sb::camera {
class StaticScene;
}  // namespace sb::camera

namespace sb::match {

struct MatchConfig;

/// The per-configuration, seed-independent half of a match's vision stage.
struct VisionAssets {
  std::shared_ptr<const camera::StaticScene> scene;  ///< renderer's static scene
  vision::Calibration calibration;                   ///< fit on the scene's landmarks
  std::shared_ptr<const vision::ColorTable> colors;  ///< lookup table of config.vision.colors
};

/// Hash of every config field VisionAssets depend on (camera static-scene key,
/// calibration model, colour classes).
std::uint64_t VisionAssetsKey(const MatchConfig& config);

/// Builds the assets of `config` (vision mode; throws std::invalid_argument
/// when built without the camera).
std::shared_ptr<const VisionAssets> BuildVisionAssets(const MatchConfig& config);

/// Thread-safe cache of VisionAssets by VisionAssetsKey. Entries are immutable and
/// live as long as the cache or a match holding them.
class VisionAssetsCache {
 public:
  /// The assets of `config`, built on the first request for its key (under the
  /// lock, so two workers asking at once build them once).
  std::shared_ptr<const VisionAssets> Get(const MatchConfig& config);
  /// Number of configurations built so far.
  std::size_t size() const;

 private:
  mutable std::mutex mu_;
  std::map<std::uint64_t, std::shared_ptr<const VisionAssets>> entries_;
};

}  // namespace sb::match
