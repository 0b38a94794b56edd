#include "match/assets.h"

#include <stdexcept>
#include <vector>

#include "common/hash.h"
#include "match/match.h"
#if SB_WITH_OSMESA
#include "sim/camera/renderer.h"
#endif

namespace sb::match {

std::uint64_t VisionAssetsKey(const MatchConfig& c) {
  Fnv1a h;
#if SB_WITH_OSMESA
  h.Add(camera::StaticSceneKey(c.camera));
#endif
  h.Add(static_cast<std::uint64_t>(c.options.calib_model));
  for (const vision::NamedColorClass& k : c.vision.colors.classes) {
    for (const char ch : k.name) h.Add(static_cast<std::uint64_t>(static_cast<unsigned char>(ch)));
    h.Add(static_cast<std::uint64_t>(k.ranges.size()));
    for (const vision::HsvRange& r : k.ranges) {
      for (int v : {r.h_min, r.h_max, r.s_min, r.s_max, r.v_min, r.v_max}) {
        h.Add(static_cast<std::uint64_t>(v));
      }
    }
    h.Add(k.model.max_angle_deg);
    for (const cv::Vec3b& p : k.model.samples) {
      h.Add(static_cast<std::uint64_t>(p[0] | p[1] << 8 | p[2] << 16));
    }
  }
  return h.value();
}

std::shared_ptr<const VisionAssets> BuildVisionAssets(const MatchConfig& c) {
#if SB_WITH_OSMESA
  auto a = std::make_shared<VisionAssets>();
  a->scene = camera::BuildStaticScene(c.camera);
  // The landmarks' exact pixels depend on the camera model only, so the fit
  // does not need a renderer with a seed.
  const camera::Renderer probe(c.camera, 0, a->scene);
  std::vector<vision::PointPair> pts;
  for (const auto& p : camera::CalibrationTargets(probe)) {
    pts.push_back({p.u, p.v, p.x, p.y, p.z});
  }
  a->calibration = vision::Calibration::Fit(
      pts, c.options.calib_model, cv::Size(c.camera.model.width_px, c.camera.model.height_px));
  a->colors = std::make_shared<const vision::ColorTable>(c.vision.colors);
  return a;
#else
  (void)c;
  throw std::invalid_argument(
      "mode vision: built without OSMesa (SB_WITH_OSMESA=OFF); use --mode truth");
#endif
}

std::shared_ptr<const VisionAssets> VisionAssetsCache::Get(const MatchConfig& config) {
  const std::uint64_t key = VisionAssetsKey(config);
  std::lock_guard<std::mutex> lock(mu_);
  const auto it = entries_.find(key);
  if (it != entries_.end()) return it->second;
  auto built = BuildVisionAssets(config);
  entries_.emplace(key, built);
  return built;
}

std::size_t VisionAssetsCache::size() const {
  std::lock_guard<std::mutex> lock(mu_);
  return entries_.size();
}

}  // namespace sb::match
