#include "io/vision_io.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "common/landmarks.h"
#include "common/pattern.h"

namespace sb::io {
namespace {

constexpr const char* kColorsHeader =
    "# Colour classes: HSV thresholds in OpenCV's 8-bit ranges (h 0..180, s and v\n"
    "# 0..255). The hue interval wraps through 180 when its first value is larger.\n";

std::vector<double> Doubles(StrictMap& m, const std::string& key, std::size_t n) {
  std::vector<double> v;
  m.Require(key, &v);
  if (v.size() != n) {
    m.Fail(m.Raw(key), key,
           "needs " + std::to_string(n) + " numbers, got " + std::to_string(v.size()));
  }
  for (double x : v) {
    if (!std::isfinite(x)) m.Fail(m.Raw(key), key, "must be finite");
  }
  return v;
}

cv::Size ReadSize(StrictMap& m, const std::string& key) {
  std::vector<int> v;
  m.Require(key, &v);
  if (v.size() != 2 || v[0] <= 0 || v[1] <= 0) {
    m.Fail(m.Raw(key), key, "must be [width, height] in pixels, both positive");
  }
  return {v[0], v[1]};
}

void EmitList(YAML::Emitter& out, const std::string& key, const std::vector<double>& v) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (double x : v) out << x;
  out << YAML::EndSeq;
}

}  // namespace

PointFile LoadPointFile(const std::string& path, const FieldGeometry& field) {
  return ParsePointFile(LoadYamlFile(path), path, field);
}

PointFile ParsePointFile(const YAML::Node& root, const std::string& path,
                         const FieldGeometry& field) {
  StrictMap top(root, path);
  PointFile out;
  std::vector<NamedLandmark> landmarks;  // built on the first name
  if (top.Has("image_size")) out.image_size = ReadSize(top, "image_size");
  const YAML::Node list = top.Raw("points");
  if (!list || !list.IsSequence() || list.size() == 0) {
    top.Fail(list ? list : YAML::Node(), "points",
             "must be a non-empty list of {u, v, x, y[, z]} or {u, v, name}");
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    StrictMap p(list[i], path, "points[" + std::to_string(i) + "]");
    vision::PointPair pp;
    p.Require("u", &pp.u);
    p.Require("v", &pp.v);
    if (p.Has("name")) {
      // A named landmark: the world point comes from the table, never from the file too.
      for (const char* key : {"x", "y", "z"}) {
        if (p.Has(key)) {
          p.Fail(list[i][key], key, "given with name: a named landmark takes no coordinates");
        }
      }
      std::string name;
      p.Get("name", &name);
      if (landmarks.empty()) landmarks = FieldLandmarks(field);
      const NamedLandmark* l = FindLandmark(landmarks, name);
      if (!l) {
        std::string close;
        for (const std::string& n : CloseLandmarkNames(landmarks, name)) {
          close += (close.empty() ? "" : ", ") + n;
        }
        p.Fail(list[i]["name"], "name",
               "'" + name + "' is not a landmark (close: " + close +
                   "; `soccerbench calibrate --list-landmarks` lists all)");
      }
      pp.x = l->point.x;
      pp.y = l->point.y;
      pp.z = l->point.z;
    } else {
      p.Require("x", &pp.x);
      p.Require("y", &pp.y);
      p.Get("z", &pp.z);
    }
    const std::pair<const char*, double> fields[] = {
        {"u", pp.u}, {"v", pp.v}, {"x", pp.x}, {"y", pp.y}, {"z", pp.z}};
    for (const auto& [key, value] : fields) {
      if (!std::isfinite(value))
        p.Fail(list[i][key] ? list[i][key] : list[i], key, "must be finite");
    }
    p.Finish();
    out.points.push_back(pp);
  }
  top.Finish();
  return out;
}

void SavePointFile(const std::string& path, const PointFile& file) {
  YAML::Emitter out;
  out.SetDoublePrecision(12);
  out << YAML::BeginMap;
  if (file.image_size) {
    out << YAML::Key << "image_size" << YAML::Value << YAML::Flow << YAML::BeginSeq
        << file.image_size->width << file.image_size->height << YAML::EndSeq;
  }
  out << YAML::Key << "points" << YAML::Value << YAML::BeginSeq;
  for (const vision::PointPair& p : file.points) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "u" << YAML::Value << p.u << YAML::Key
        << "v" << YAML::Value << p.v << YAML::Key << "x" << YAML::Value << p.x << YAML::Key << "y"
        << YAML::Value << p.y << YAML::Key << "z" << YAML::Value << p.z << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  WriteFileAtomic(path, std::string(out.c_str()) + "\n");
}

vision::Calibration LoadCalibration(const std::string& path) {
  return ParseCalibration(LoadYamlFile(path), path);
}

vision::Calibration ParseCalibration(const YAML::Node& root, const std::string& path) {
  StrictMap top(root, path);
  vision::CalibrationParams p;
  if (!top.Has("model")) top.Fail(top.Raw("model"), "model", "is missing");
  top.GetChoice("model", &p.model);
  p.image_size = ReadSize(top, "image_size");
  top.Get("rms_mm", &p.rms_mm);
  top.Get("num_points", &p.num_points);
  switch (p.model) {
    case vision::CalibModel::kBilinear:
      p.bilinear_a = Doubles(top, "bilinear_a", 4);
      p.bilinear_b = Doubles(top, "bilinear_b", 4);
      break;
    case vision::CalibModel::kHomography:
      p.homography = Doubles(top, "homography", 9);
      break;
    case vision::CalibModel::kCamera:
      p.camera_matrix = Doubles(top, "camera_matrix", 4);
      p.distortion = Doubles(top, "distortion", 2);
      p.rvec = Doubles(top, "rvec", 3);
      p.tvec = Doubles(top, "tvec", 3);
      break;
  }
  top.Finish();
  try {
    return vision::Calibration::FromParams(p);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(path + ": " + e.what());
  }
}

std::string CalibrationToYaml(const vision::Calibration& calib) {
  const vision::CalibrationParams& p = calib.params();
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "model" << YAML::Value << ChoiceName(p.model);
  out << YAML::Key << "image_size" << YAML::Value << YAML::Flow << YAML::BeginSeq
      << p.image_size.width << p.image_size.height << YAML::EndSeq;
  out << YAML::Key << "rms_mm" << YAML::Value << p.rms_mm;
  out << YAML::Key << "num_points" << YAML::Value << p.num_points;
  switch (p.model) {
    case vision::CalibModel::kBilinear:
      EmitList(out, "bilinear_a", p.bilinear_a);
      EmitList(out, "bilinear_b", p.bilinear_b);
      break;
    case vision::CalibModel::kHomography:
      EmitList(out, "homography", p.homography);
      break;
    case vision::CalibModel::kCamera:
      EmitList(out, "camera_matrix", p.camera_matrix);
      EmitList(out, "distortion", p.distortion);
      EmitList(out, "rvec", p.rvec);
      EmitList(out, "tvec", p.tvec);
      break;
  }
  out << YAML::EndMap;
  return std::string("# soccerbench calibration (image -> world); pixels and metres\n") +
         out.c_str() + "\n";
}

void SaveCalibration(const std::string& path, const vision::Calibration& calib) {
  WriteFileAtomic(path, CalibrationToYaml(calib));
}

namespace {

// One HSV box from `{h: [lo, hi], s: [lo, hi], v: [lo, hi]}`; channels absent keep
// `base`'s values unless `need_all`.
vision::HsvRange ParseRange(StrictMap& m, const YAML::Node& at, vision::HsvRange base,
                            bool need_all) {
  auto pair = [&](const char* key, int hi, int* lo_out, int* hi_out) {
    if (!m.Has(key)) {
      if (need_all) m.Fail(at, key, "is missing (a new class needs h, s and v)");
      return;
    }
    std::vector<int> v;
    m.Get(key, &v);
    if (v.size() != 2 || v[0] < 0 || v[1] < 0 || v[0] > hi || v[1] > hi) {
      m.Fail(m.Raw(key), key, "must be [lo, hi] within 0.." + std::to_string(hi));
    }
    if (std::string(key) != "h" && v[0] > v[1]) m.Fail(m.Raw(key), key, "lo > hi");
    *lo_out = v[0];
    *hi_out = v[1];
  };
  pair("h", 180, &base.h_min, &base.h_max);
  pair("s", 255, &base.s_min, &base.s_max);
  pair("v", 255, &base.v_min, &base.v_max);
  m.Finish();
  return base;
}

}  // namespace

vision::ColorClasses ParseColorClasses(StrictMap& map) {
  vision::ColorClasses c;
  for (const std::string& name : map.Keys()) {
    const YAML::Node node = map.Raw(name);
    if (!IsColorClassName(name) || name == "none") {
      map.Fail(node, name, "a colour-class name is lowercase letters, digits and _ (not 'none')");
    }
    const vision::NamedColorClass* known = c.Get(name);
    std::vector<vision::HsvRange> ranges;
    if (node.IsSequence()) {
      // A list is a union of boxes and replaces the class; each box is complete.
      if (node.size() == 0 || node.size() > 16) {
        map.Fail(node, name, "a list of 1 to 16 HSV ranges");
      }
      for (std::size_t k = 0; k < node.size(); ++k) {
        StrictMap m(node[k], map.file(), name + "[" + std::to_string(k) + "]");
        if (!node[k].IsMap()) map.Fail(node[k], name, "each range is {h: [lo, hi], s: .., v: ..}");
        ranges.push_back(ParseRange(m, node[k], {}, true));
      }
    } else if (node.IsMap() && node["samples"]) {
      // A sample-trained class: RGB triples (like the palette) and an angle.
      StrictMap m = map.Child(name);
      vision::ColorSampleModel model;
      const YAML::Node list = m.Raw("samples");
      if (!list.IsSequence() || list.size() == 0 || list.size() > 4096) {
        m.Fail(list, "samples", "a list of 1 to 4096 RGB triples [r, g, b]");
      }
      for (const YAML::Node& item : list) {
        std::vector<int> rgb;
        try {
          rgb = item.as<std::vector<int>>();
        } catch (const YAML::Exception&) {
          m.Fail(item, "samples", "each sample is [r, g, b] of integers");
        }
        if (rgb.size() != 3 || *std::min_element(rgb.begin(), rgb.end()) < 0 ||
            *std::max_element(rgb.begin(), rgb.end()) > 255) {
          m.Fail(item, "samples", "each sample is [r, g, b] within 0..255");
        }
        model.samples.emplace_back(static_cast<uchar>(rgb[2]), static_cast<uchar>(rgb[1]),
                                   static_cast<uchar>(rgb[0]));
      }
      m.Get("max_angle_deg", &model.max_angle_deg);
      if (!(model.max_angle_deg > 0 && model.max_angle_deg <= 45)) {
        m.Fail(m.Raw("max_angle_deg"), "max_angle_deg", "must be in (0, 45]");
      }
      m.Finish();
      c.SetModel(name, std::move(model));
      continue;
    } else if (node.IsMap()) {
      StrictMap m = map.Child(name);
      const bool boxed = known && !known->ranges.empty();
      ranges.push_back(
          ParseRange(m, node, boxed ? known->ranges.front() : vision::HsvRange{}, !boxed));
    } else {
      map.Fail(node, name, "must be {h: [lo, hi], s: [lo, hi], v: [lo, hi]} or a list of them");
    }
    c.Set(name, std::move(ranges));
  }
  return c;
}

vision::ColorClasses LoadColorClasses(const std::string& path) {
  return ParseColorClassesFile(LoadYamlFile(path), path);
}

vision::ColorClasses ParseColorClassesFile(const YAML::Node& root, const std::string& path) {
  StrictMap top(root, path);
  vision::ColorClasses c = ParseColorClasses(top);
  top.Finish();
  try {
    c.Validate();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(path + ": " + e.what());
  }
  return c;
}

std::vector<vision::ClassSamples> LoadColorSamples(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  StrictMap top(root, path);
  std::vector<vision::ClassSamples> out;
  if (!root.IsMap() || root.size() == 0) top.Fail(root, "samples", "expected class: [points]");
  for (const std::string& name : top.Keys()) {
    const YAML::Node list = top.Raw(name);
    if (!IsColorClassName(name) || name == "none") {
      top.Fail(list, name, "a colour-class name is lowercase letters, digits and _");
    }
    if (!list.IsSequence() || list.size() == 0 || list.size() > 100000) {
      top.Fail(list, name, "a list of points [u, v] and rectangles {rect: [x, y, w, h]}");
    }
    vision::ClassSamples cs{name, {}};
    for (std::size_t k = 0; k < list.size(); ++k) {
      const YAML::Node item = list[k];
      std::vector<int> v;
      bool rect = false;
      try {
        if (item.IsMap()) {
          StrictMap m(item, path, name + "[" + std::to_string(k) + "]");
          m.Require("rect", &v);
          m.Finish();
          rect = true;
        } else {
          v = item.as<std::vector<int>>();
        }
      } catch (const YAML::Exception&) {
        top.Fail(item, name, "item " + std::to_string(k) + ": integers expected");
      }
      if ((rect && (v.size() != 4 || v[2] <= 0 || v[3] <= 0)) || (!rect && v.size() != 2)) {
        top.Fail(item, name,
                 "item " + std::to_string(k) + ": a point [u, v] or {rect: [x, y, w, h]}");
      }
      cs.areas.push_back(rect ? cv::Rect(v[0], v[1], v[2], v[3]) : cv::Rect(v[0], v[1], 1, 1));
    }
    out.push_back(std::move(cs));
  }
  return out;
}

std::string ColorClassesToYaml(const vision::ColorClasses& classes) {
  std::ostringstream out;
  out << kColorsHeader;
  const auto box = [&](const vision::HsvRange& r) {
    out << "{h: [" << r.h_min << ", " << r.h_max << "], s: [" << r.s_min << ", " << r.s_max
        << "], v: [" << r.v_min << ", " << r.v_max << "]}";
  };
  for (const vision::NamedColorClass& k : classes.classes) {
    out << k.name << ": ";
    if (!k.model.samples.empty()) {
      out << "{max_angle_deg: " << k.model.max_angle_deg << ", samples: [";
      for (std::size_t i = 0; i < k.model.samples.size(); ++i) {
        const cv::Vec3b& p = k.model.samples[i];
        out << (i ? ", " : "") << "[" << int{p[2]} << ", " << int{p[1]} << ", " << int{p[0]} << "]";
      }
      out << "]}\n";
      continue;
    }
    if (k.ranges.size() == 1) {
      box(k.ranges.front());
    } else {
      out << "[";
      for (std::size_t i = 0; i < k.ranges.size(); ++i) {
        if (i) out << ", ";
        box(k.ranges[i]);
      }
      out << "]";
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace sb::io
