#include "vision/colors.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sb::vision {

const char* ColorClassName(ColorClass c) {
  switch (c) {
    case ColorClass::kNone:
      return "none";
    case ColorClass::kBall:
      return "ball";
    case ColorClass::kYellow:
      return "yellow";
    case ColorClass::kBlue:
      return "blue";
    case ColorClass::kRed:
      return "red";
    case ColorClass::kGreen:
      return "green";
    case ColorClass::kMagenta:
      return "magenta";
  }
  return "?";
}

bool HsvRange::Contains(int h, int s, int v) const {
  const bool hue = h_min <= h_max ? (h >= h_min && h <= h_max) : (h >= h_min || h <= h_max);
  return hue && s >= s_min && s <= s_max && v >= v_min && v <= v_max;
}

const HsvRange& ColorClasses::at(ColorClass c) const {
  switch (c) {
    case ColorClass::kBall:
      return ball;
    case ColorClass::kYellow:
      return yellow;
    case ColorClass::kBlue:
      return blue;
    case ColorClass::kRed:
      return red;
    case ColorClass::kGreen:
      return green;
    case ColorClass::kMagenta:
      return magenta;
    case ColorClass::kNone:
      break;
  }
  throw std::invalid_argument("ColorClasses::at: no range for class 'none'");
}

HsvRange& ColorClasses::at(ColorClass c) {
  return const_cast<HsvRange&>(static_cast<const ColorClasses&>(*this).at(c));
}

void ColorClasses::Validate() const {
  for (int i = 1; i < kNumColorClasses; ++i) {
    const auto c = static_cast<ColorClass>(i);
    const HsvRange& r = at(c);
    const std::string name = std::string("colors.") + ColorClassName(c);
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
  for (int qb = 0; qb < 64; ++qb) {
    for (int qg = 0; qg < 64; ++qg) {
      for (int qr = 0; qr < 64; ++qr) {
        // Classify the centre of the quantisation bin.
        int h = 0, s = 0, v = 0;
        BgrToHsv(qb * 4 + 2, qg * 4 + 2, qr * 4 + 2, &h, &s, &v);
        std::uint8_t label = 0;
        for (int c = 1; c < kNumColorClasses; ++c) {
          if (classes_.at(static_cast<ColorClass>(c)).Contains(h, s, v)) {
            label = static_cast<std::uint8_t>(c);
            break;
          }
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
