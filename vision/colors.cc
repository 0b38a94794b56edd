#include "vision/colors.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/pattern.h"

namespace sb::vision {

bool HsvRange::Contains(int h, int s, int v) const {
  const bool hue = h_min <= h_max ? (h >= h_min && h <= h_max) : (h >= h_min || h <= h_max);
  return hue && s >= s_min && s <= s_max && v >= v_min && v <= v_max;
}

std::vector<NamedColorClass> DefaultColorClasses() {
  // Saturated classes start at s 150 and pale ones end at s 142, so saturation
  // alone keeps red from pink, blue from sky_blue and green from light_green.
  return {
      {"ball", {{7, 20, 170, 255, 25, 255}}, {}},        // orange (dark limb kept, white mixes not)
      {"yellow", {{21, 40, 150, 255, 60, 255}}, {}},     // yellow team shape
      {"blue", {{100, 130, 150, 255, 60, 255}}, {}},     // blue team shape
      {"red", {{172, 4, 150, 255, 60, 255}}, {}},        // hue wraps through 180
      {"green", {{45, 80, 150, 255, 50, 255}}, {}},      //
      {"magenta", {{138, 165, 150, 255, 60, 255}}, {}},  //
      {"cyan", {{82, 98, 150, 255, 60, 255}}, {}},       //
      {"pink", {{156, 177, 55, 142, 80, 255}}, {}},      // pale: hue of magenta-red, low saturation
      {"sky_blue", {{94, 114, 55, 142, 80, 255}}, {}},   // pale blue
      {"light_green", {{45, 80, 55, 142, 80, 255}}, {}},  // pale green
  };
}

ColorClass ColorClasses::Find(std::string_view name) const {
  for (size_t i = 0; i < classes.size(); ++i) {
    if (classes[i].name == name) return static_cast<ColorClass>(i + 1);
  }
  return kNoClass;
}

ColorClass ColorClasses::Require(std::string_view name, const std::string& needed_by) const {
  const ColorClass c = Find(name);
  if (c != kNoClass) return c;
  std::string known;
  for (const NamedColorClass& k : classes) known += (known.empty() ? "" : ", ") + k.name;
  throw std::invalid_argument(needed_by + ": no colour class '" + std::string(name) +
                              "' (classes: " + known + ")");
}

const std::string& ColorClasses::Name(ColorClass c) const {
  static const std::string kNone = "none";
  if (c == kNoClass || c > classes.size()) return kNone;
  return classes[c - 1u].name;
}

const NamedColorClass* ColorClasses::Get(std::string_view name) const {
  const ColorClass c = Find(name);
  return c == kNoClass ? nullptr : &classes[c - 1u];
}

void ColorClasses::Set(const std::string& name, std::vector<HsvRange> ranges) {
  const ColorClass c = Find(name);
  if (c != kNoClass) {
    classes[c - 1u].ranges = std::move(ranges);
    classes[c - 1u].model = {};
  } else {
    classes.push_back({name, std::move(ranges), {}});
  }
}

void ColorClasses::SetModel(const std::string& name, ColorSampleModel model) {
  const ColorClass c = Find(name);
  if (c != kNoClass) {
    classes[c - 1u].ranges.clear();
    classes[c - 1u].model = std::move(model);
  } else {
    classes.push_back({name, {}, std::move(model)});
  }
}

void ColorClasses::Validate() const {
  if (classes.size() > static_cast<size_t>(kMaxColorClasses)) {
    throw std::invalid_argument("colors: " + std::to_string(classes.size()) + " classes, at most " +
                                std::to_string(kMaxColorClasses));
  }
  for (const char* need : {"ball", "yellow", "blue"}) {
    if (Find(need) == kNoClass) {
      throw std::invalid_argument(std::string("colors: class '") + need + "' is required");
    }
  }
  for (size_t i = 0; i < classes.size(); ++i) {
    const NamedColorClass& k = classes[i];
    const std::string name = "colors." + k.name;
    if (!IsColorClassName(k.name) || k.name == "none") {
      throw std::invalid_argument(name +
                                  ": a class name is lowercase letters, digits and _ "
                                  "(not 'none')");
    }
    for (size_t j = 0; j < i; ++j) {
      if (classes[j].name == k.name) throw std::invalid_argument(name + ": defined twice");
    }
    if (k.ranges.empty() == k.model.samples.empty()) {
      throw std::invalid_argument(name + ": give HSV ranges or samples (exactly one)");
    }
    if (!k.model.samples.empty()) {
      if (k.model.samples.size() > 4096) throw std::invalid_argument(name + ": over 4096 samples");
      if (!(k.model.max_angle_deg > 0 && k.model.max_angle_deg <= 45)) {
        throw std::invalid_argument(name + ".max_angle_deg: must be in (0, 45]");
      }
    }
    for (const HsvRange& r : k.ranges) {
      auto check = [&](int value, int hi, const char* field) {
        if (value < 0 || value > hi) {
          throw std::invalid_argument(name + "." + field + " = " + std::to_string(value) +
                                      " is outside 0.." + std::to_string(hi));
        }
      };
      check(r.h_min, 180, "h_min");
      check(r.h_max, 180, "h_max");
      check(r.s_min, 255, "s_min");
      check(r.s_max, 255, "s_max");
      check(r.v_min, 255, "v_min");
      check(r.v_max, 255, "v_max");
      if (r.s_min > r.s_max) throw std::invalid_argument(name + ": s_min > s_max");
      if (r.v_min > r.v_max) throw std::invalid_argument(name + ": v_min > v_max");
    }
  }
}

void BgrToHsv(int b, int g, int r, int* h, int* s, int* v) {
  const int mx = std::max({b, g, r}), mn = std::min({b, g, r});
  *v = mx;
  const int delta = mx - mn;
  *s = mx == 0 ? 0 : (255 * delta + mx / 2) / mx;
  if (delta == 0) {
    *h = 0;
    return;
  }
  double hd;
  if (mx == r) {
    hd = 60.0 * (g - b) / delta;
  } else if (mx == g) {
    hd = 120.0 + 60.0 * (b - r) / delta;
  } else {
    hd = 240.0 + 60.0 * (r - g) / delta;
  }
  if (hd < 0) hd += 360.0;
  *h = static_cast<int>(std::lround(hd / 2.0)) % 180;  // hd >= 0: lround = +0.5 floor
}

ColorTable::ColorTable(const ColorClasses& classes) : classes_(classes), lut_(64 * 64 * 64, 0) {
  classes_.Validate();
  // Sample models as unit BGR directions and brightness.
  struct Unit {
    double b, g, r, bright;
  };
  std::vector<std::vector<Unit>> units(classes_.classes.size());
  std::vector<double> cos_min(classes_.classes.size(), 1.0);
  for (size_t c = 0; c < classes_.classes.size(); ++c) {
    const ColorSampleModel& m = classes_.classes[c].model;
    cos_min[c] = std::cos(m.max_angle_deg * 3.14159265358979323846 / 180.0);
    for (const cv::Vec3b& p : m.samples) {
      const double n = std::sqrt(1.0 * p[0] * p[0] + 1.0 * p[1] * p[1] + 1.0 * p[2] * p[2]);
      if (n < 1.0) continue;  // black has no colour direction
      units[c].push_back({p[0] / n, p[1] / n, p[2] / n, 1.0 * std::max({p[0], p[1], p[2]})});
    }
  }
  for (int qb = 0; qb < 64; ++qb) {
    for (int qg = 0; qg < 64; ++qg) {
      for (int qr = 0; qr < 64; ++qr) {
        // Classify the centre of the quantisation bin.
        const int b = qb * 4 + 2, g = qg * 4 + 2, r = qr * 4 + 2;
        int h = 0, s = 0, v = 0;
        BgrToHsv(b, g, r, &h, &s, &v);
        const double n = std::sqrt(1.0 * b * b + 1.0 * g * g + 1.0 * r * r);
        std::uint8_t label = 0;
        for (size_t c = 0; c < classes_.classes.size() && label == 0; ++c) {
          bool in = false;
          for (const HsvRange& range : classes_.classes[c].ranges)
            in = in || range.Contains(h, s, v);
          for (size_t k = 0; k < units[c].size() && !in; ++k) {
            const Unit& u = units[c][k];
            in = (u.b * b + u.g * g + u.r * r) >= cos_min[c] * n && v >= 0.4 * u.bright &&
                 v <= 2.5 * u.bright;
          }
          if (in) label = static_cast<std::uint8_t>(c + 1);
        }
        lut_[(qb << 12) | (qg << 6) | qr] = label;
      }
    }
  }
}

cv::Mat ColorTable::ClassifyImage(const cv::Mat& bgr) const {
  CV_Assert(bgr.type() == CV_8UC3);
  cv::Mat out(bgr.size(), CV_8U);
  for (int y = 0; y < bgr.rows; ++y) {
    const std::uint8_t* in = bgr.ptr<std::uint8_t>(y);
    std::uint8_t* o = out.ptr<std::uint8_t>(y);
    for (int x = 0; x < bgr.cols; ++x) o[x] = static_cast<std::uint8_t>(Classify(in + 3 * x));
  }
  return out;
}

}  // namespace sb::vision
