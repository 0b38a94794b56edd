#include "io/camera_io.h"

#include <sstream>
#include <stdexcept>
#include <vector>

#include "common/pattern.h"

namespace sb::io {
namespace {

// The scene's own colours; every other palette key paints a colour class.
constexpr const char* kSceneColors[] = {"field",    "line",      "wall",      "wall_top",
                                        "surround", "robot_top", "robot_side"};

// The keys the retired `model:` and `imperfections:` blocks held, now at the top level.
constexpr const char* kModelKeys =
    "width_px, height_px, position, tilt_deg, roll_deg, yaw_deg, fov_y_deg, k1, k2";
constexpr const char* kImperfectionKeys =
    "noise_sigma, vignetting, lighting_gradient, light_gain, flicker, exposure_s, drop_rate, "
    "max_blur_samples";

template <typename T>
void GetInRange(StrictMap& m, const std::string& key, std::optional<T>* out, T lo, T hi) {
  if (!m.Has(key)) return;
  T v{};
  m.Get(key, &v);
  if (!(v >= lo && v <= hi)) {
    std::ostringstream s;
    s << "must be in [" << lo << ", " << hi << "]";
    m.Fail(m.Raw(key), key, s.str());
  }
  *out = v;
}

// A key whose range the camera's own Validate checks (below, with the key's line).
template <typename T>
void GetAny(StrictMap& m, const std::string& key, std::optional<T>* out) {
  if (!m.Has(key)) return;
  T v{};
  m.Get(key, &v);
  *out = v;
}

cv::Vec3b ReadColor(StrictMap& map, const std::string& key) {
  const YAML::Node node = map.Raw(key);
  std::vector<int> rgb;
  try {
    rgb = node.as<std::vector<int>>();
  } catch (const YAML::Exception&) {
    map.Fail(node, key, "must be an RGB triple [r, g, b] of integers");
  }
  if (rgb.size() != 3) map.Fail(node, key, "must be an RGB triple [r, g, b]");
  for (int c : rgb) {
    if (c < 0 || c > 255) map.Fail(node, key, "colour components must be in [0, 255]");
  }
  return cv::Vec3b(static_cast<uchar>(rgb[2]), static_cast<uchar>(rgb[1]),
                   static_cast<uchar>(rgb[0]));
}

void ReadPalette(StrictMap& map, std::vector<camera::ClassColor>* palette) {
  StrictMap m = map.Child("palette");
  for (const char* key : kSceneColors) m.Has(key);  // the scene's keys are asked for by name
  for (const std::string& key : m.Keys()) {
    if (!IsColorClassName(key)) {
      m.Fail(m.Raw(key), key, "a colour-class name is lowercase letters, digits and _");
    }
    const cv::Vec3b bgr = ReadColor(m, key);
    bool known = false;
    for (camera::ClassColor& cc : *palette) {
      if (cc.name == key) {
        cc.bgr = bgr;
        known = true;
      }
    }
    if (!known) palette->push_back({key, bgr});
  }
  m.Finish();
}

// The old form, refused with the new one: `model: {fov_y_deg: 40}` is `fov_y_deg: 40`.
void RefuseOldBlocks(StrictMap& map) {
  for (const std::string& key : map.Keys()) {
    const char* keys = key == "model"           ? kModelKeys
                       : key == "imperfections" ? kImperfectionKeys
                                                : "";
    if (*keys == '\0') continue;
    const YAML::Node node = map.Raw(key);
    std::string example;
    if (node.IsMap() && node.size() > 0) {
      const auto first = node.begin();
      std::ostringstream s;
      s << first->first.Scalar() << ": "
        << (first->second.IsScalar() ? first->second.Scalar() : "...");
      example = " ('" + s.str() + "', not '" + key + ": {" + s.str() + "}')";
    }
    map.Fail(node, key,
             "is no longer a block: write its keys (" + std::string(keys) +
                 ") at the top level of the camera description" + example +
                 "; see docs/notes/camera.md");
  }
}

}  // namespace

void ReadCameraOverrides(StrictMap& map, match::CameraOverrides* o) {
  RefuseOldBlocks(map);
  match::CameraOverrides c = *o;
  // Pose and lens.
  GetAny(map, "width_px", &c.width_px);
  GetAny(map, "height_px", &c.height_px);
  if (map.Has("position")) {
    const YAML::Node node = map.Raw("position");
    std::vector<double> p;
    try {
      p = node.as<std::vector<double>>();
    } catch (const YAML::Exception&) {
      map.Fail(node, "position", "must be [x, y, z] in metres");
    }
    if (p.size() != 3) map.Fail(node, "position", "must be [x, y, z] in metres");
    c.position = Vec3{p[0], p[1], p[2]};
  }
  GetInRange(map, "tilt_deg", &c.tilt_deg, -45.0, 45.0);
  GetAny(map, "roll_deg", &c.roll_deg);
  GetAny(map, "yaw_deg", &c.yaw_deg);
  GetAny(map, "fov_y_deg", &c.fov_y_deg);
  GetInRange(map, "k1", &c.k1, -1.0, 1.0);
  GetAny(map, "k2", &c.k2);
  // Imperfections.
  GetInRange(map, "noise_sigma", &c.noise_sigma, 0.0, 255.0);
  GetInRange(map, "vignetting", &c.vignetting, 0.0, 1.0);
  GetAny(map, "lighting_gradient", &c.lighting_gradient);
  GetAny(map, "light_gain", &c.light_gain);
  GetInRange(map, "flicker", &c.flicker, 0.0, 1.0);
  GetInRange(map, "exposure_s", &c.exposure_s, 0.0, 0.035);
  GetInRange(map, "drop_rate", &c.drop_rate, 0.0, 0.95);
  GetAny(map, "max_blur_samples", &c.max_blur_samples);
  ReadPalette(map, &c.palette);
  map.Finish();
  // The camera's own checks over the defaults (distortion against the lens, ranges),
  // pointed at the key's line: Validate names the field ("camera config: model.k1: ...").
  camera::CameraConfig cam;
  match::ApplyCameraOverrides(c, &cam);
  try {
    cam.Validate();
  } catch (const std::invalid_argument& e) {
    std::string what = e.what();
    const std::string prefix = "camera config: ";
    if (what.rfind(prefix, 0) == 0) what = what.substr(prefix.size());
    const size_t colon = what.find(':');
    std::string field = what.substr(0, colon);
    const std::string message = colon == std::string::npos ? what : what.substr(colon + 2);
    for (const char* group : {"model.", "imperfections.", "palette."}) {
      if (field.rfind(group, 0) == 0) field = field.substr(std::string(group).size());
    }
    field = field.substr(0, field.find('.'));           // position.z -> position
    if (field == "k1" && !map.Has("k1")) field = "k2";  // the distortion check names k1
    map.Fail(map.Has(field) ? map.Raw(field) : YAML::Node(), field, message);
  }
  *o = c;
}

match::CameraOverrides LoadCameraFile(const std::string& path) {
  StrictMap map(LoadYamlFile(path), path);
  if (map.Has("camera")) {
    map.Fail(map.Raw("camera"), "camera",
             "a camera file holds the keys of a camera: block at its top level, without the "
             "camera: line");
  }
  match::CameraOverrides o;
  ReadCameraOverrides(map, &o);
  return o;
}

}  // namespace sb::io
