#include "io/camera_io.h"

#include <stdexcept>
#include <vector>

#include "common/pattern.h"

namespace sb::io {
namespace {

void ReadColor(StrictMap& map, const std::string& key, cv::Vec3b* bgr) {
  if (!map.Has(key)) return;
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
  *bgr =
      cv::Vec3b(static_cast<uchar>(rgb[2]), static_cast<uchar>(rgb[1]), static_cast<uchar>(rgb[0]));
}

// The node of a dotted key ("model.fov_y_deg") for its line number; a null
// node (no line) when the key was not in the file.
YAML::Node Find(StrictMap& map, const std::string& dotted) {
  const size_t dot = dotted.find('.');
  if (!map.Has(dotted.substr(0, dot))) return YAML::Node();
  YAML::Node cur = map.Raw(dotted.substr(0, dot));
  if (dot == std::string::npos) return cur;
  const std::string rest = dotted.substr(dot + 1);
  const size_t dot2 = rest.find('.');
  const std::string key = rest.substr(0, dot2);
  if (!cur.IsMap() || !cur[key]) return cur;
  return cur[key];
}

}  // namespace

void ReadCameraConfig(StrictMap& map, camera::CameraConfig* config) {
  camera::CameraConfig c = *config;
  {
    StrictMap m = map.Child("model");
    m.Get("width_px", &c.model.width_px);
    m.Get("height_px", &c.model.height_px);
    if (m.Has("position")) {
      const YAML::Node node = m.Raw("position");
      std::vector<double> p;
      try {
        p = node.as<std::vector<double>>();
      } catch (const YAML::Exception&) {
        m.Fail(node, "position", "must be [x, y, z] in metres");
      }
      if (p.size() != 3) m.Fail(node, "position", "must be [x, y, z] in metres");
      c.model.position = {p[0], p[1], p[2]};
    }
    m.Get("tilt_deg", &c.model.tilt_deg);
    m.Get("roll_deg", &c.model.roll_deg);
    m.Get("yaw_deg", &c.model.yaw_deg);
    m.Get("fov_y_deg", &c.model.fov_y_deg);
    m.Get("k1", &c.model.k1);
    m.Get("k2", &c.model.k2);
    m.Finish();
  }
  {
    StrictMap m = map.Child("imperfections");
    camera::Imperfections& im = c.imperfections;
    m.Get("noise_sigma", &im.noise_sigma);
    m.Get("vignetting", &im.vignetting);
    m.Get("lighting_gradient", &im.lighting_gradient);
    m.Get("light_gain", &im.light_gain);
    m.Get("flicker", &im.flicker);
    m.Get("exposure_s", &im.exposure_s);
    m.Get("drop_rate", &im.drop_rate);
    m.Get("max_blur_samples", &im.max_blur_samples);
    m.Finish();
  }
  {
    StrictMap m = map.Child("palette");
    camera::Palette& p = c.palette;
    ReadColor(m, "field", &p.field);
    ReadColor(m, "line", &p.line);
    ReadColor(m, "wall", &p.wall);
    ReadColor(m, "wall_top", &p.wall_top);
    ReadColor(m, "surround", &p.surround);
    ReadColor(m, "robot_top", &p.robot_top);
    ReadColor(m, "robot_side", &p.robot_side);
    // Every other key paints a colour class (ball, yellow, blue, red, cyan, ...).
    for (const std::string& key : m.Keys()) {
      if (key == "field" || key == "line" || key == "wall" || key == "wall_top" ||
          key == "surround" || key == "robot_top" || key == "robot_side") {
        continue;
      }
      if (!IsColorClassName(key)) {
        m.Fail(m.Raw(key), key, "a colour-class name is lowercase letters, digits and _");
      }
      cv::Vec3b bgr;
      ReadColor(m, key, &bgr);
      bool known = false;
      for (camera::ClassColor& cc : p.classes) {
        if (cc.name == key) {
          cc.bgr = bgr;
          known = true;
        }
      }
      if (!known) p.classes.push_back({key, bgr});
    }
    m.Finish();
  }
  map.Finish();
  try {
    c.Validate();
  } catch (const std::invalid_argument& e) {
    // Validate names the field ("camera config: model.fov_y_deg: ..."): point at its line.
    const std::string what = e.what();
    const std::string prefix = "camera config: ";
    std::string key = what;
    if (what.rfind(prefix, 0) == 0) key = what.substr(prefix.size());
    const size_t colon = key.find(':');
    const std::string field = key.substr(0, colon);
    const std::string message = colon == std::string::npos ? key : key.substr(colon + 2);
    map.Fail(Find(map, field), field, message);
  }
  *config = c;
}

camera::CameraConfig LoadCameraConfig(const std::string& path, const camera::CameraConfig& base) {
  StrictMap map(LoadYamlFile(path), path);
  camera::CameraConfig c = base;
  ReadCameraConfig(map, &c);
  return c;
}

}  // namespace sb::io
