#include "io/vision_io.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "common/landmarks.h"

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

vision::ColorClasses ParseColorClasses(StrictMap& map) {
  vision::ColorClasses c;
  for (int i = 1; i < vision::kNumColorClasses; ++i) {
    const auto cls = static_cast<vision::ColorClass>(i);
    const std::string name = vision::ColorClassName(cls);
    if (!map.Has(name)) {
      map.Raw(name);
      continue;
    }
    StrictMap m = map.Child(name);
    vision::HsvRange& r = c.at(cls);
    auto pair = [&](const char* key, int hi, int* lo_out, int* hi_out) {
      if (!m.Has(key)) return;
      std::vector<int> v;
      m.Get(key, &v);
      if (v.size() != 2 || v[0] < 0 || v[1] < 0 || v[0] > hi || v[1] > hi) {
        m.Fail(m.Raw(key), key, "must be [lo, hi] within 0.." + std::to_string(hi));
      }
      if (std::string(key) != "h" && v[0] > v[1]) m.Fail(m.Raw(key), key, "lo > hi");
      *lo_out = v[0];
      *hi_out = v[1];
    };
    pair("h", 180, &r.h_min, &r.h_max);
    pair("s", 255, &r.s_min, &r.s_max);
    pair("v", 255, &r.v_min, &r.v_max);
    m.Finish();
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

std::string ColorClassesToYaml(const vision::ColorClasses& classes) {
  std::ostringstream out;
  out << kColorsHeader;
  for (int i = 1; i < vision::kNumColorClasses; ++i) {
    const auto cls = static_cast<vision::ColorClass>(i);
    const vision::HsvRange& r = classes.at(cls);
    out << vision::ColorClassName(cls) << ": {h: [" << r.h_min << ", " << r.h_max << "], s: ["
        << r.s_min << ", " << r.s_max << "], v: [" << r.v_min << ", " << r.v_max << "]}\n";
  }
  return out.str();
}

}  // namespace sb::io
