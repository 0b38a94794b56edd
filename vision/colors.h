#pragma once
// Colour classes for the ball and the robot patches. Thresholds live in HSV
// (OpenCV 8-bit ranges: h 0..180, s and v 0..255): hue survives the brightness
// changes of vignetting and flicker that move every RGB channel at once. A
// 64^3 lookup table on quantised BGR makes classification one memory read.

#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/types.h"

namespace sb::vision {

/// What a pixel can be.
enum class ColorClass : std::uint8_t { kNone = 0, kBall, kYellow, kBlue, kRed, kGreen, kMagenta };

/// Number of ColorClass values, kNone included.
inline constexpr int kNumColorClasses = 7;

/// Lowercase name: "none", "ball", "yellow", "blue", "red", "green", "magenta".
const char* ColorClassName(ColorClass c);

/// The team patch colour of a team.
constexpr ColorClass TeamColorClass(TeamColor t) {
  return t == TeamColor::kYellow ? ColorClass::kYellow : ColorClass::kBlue;
}

/// The ID patch colour of robot id 0, 1, 2 (red, green, magenta).
constexpr ColorClass IdColorClass(int id) {
  return id == 0 ? ColorClass::kRed : id == 1 ? ColorClass::kGreen : ColorClass::kMagenta;
}

/// An HSV box; the hue interval wraps through 180 when h_min > h_max.
struct HsvRange {
  int h_min = 0;    ///< 0..180
  int h_max = 180;  ///< 0..180
  int s_min = 0;    ///< 0..255
  int s_max = 255;  ///< 0..255
  int v_min = 0;    ///< 0..255
  int v_max = 255;  ///< 0..255
  /// True when (h, s, v) lies inside (hue wrapping allowed).
  bool Contains(int h, int s, int v) const;
  /// Exact equality.
  bool operator==(const HsvRange&) const = default;
};

/// Thresholds of every class; defaults match DESIGN.md's palette (ball orange
/// RGB 255,120,0 -> h 14; yellow 255,230,0 -> 27; blue 0,60,255 -> 113;
/// red 230,0,0 -> 0; green 0,200,0 -> 60; magenta 230,0,230 -> 150).
struct ColorClasses {
  HsvRange ball{7, 20, 170, 255, 25, 255};        ///< orange ball (dark limb kept, white mixes not)
  HsvRange yellow{21, 40, 150, 255, 60, 255};     ///< yellow team patch
  HsvRange blue{100, 130, 150, 255, 60, 255};     ///< blue team patch
  HsvRange red{172, 4, 150, 255, 60, 255};        ///< id 0 patch (hue wraps)
  HsvRange green{45, 80, 150, 255, 50, 255};      ///< id 1 patch
  HsvRange magenta{138, 165, 150, 255, 60, 255};  ///< id 2 patch

  /// The range of class c (c != kNone).
  const HsvRange& at(ColorClass c) const;
  /// Mutable range of class c (c != kNone).
  HsvRange& at(ColorClass c);
  /// Throws std::invalid_argument naming the class and field out of range.
  void Validate() const;
  /// Exact equality.
  bool operator==(const ColorClasses&) const = default;
};

/// OpenCV's 8-bit BGR -> HSV conversion of one pixel (h 0..180).
void BgrToHsv(int b, int g, int r, int* h, int* s, int* v);

/// 64^3 lookup table on BGR quantised to 6 bits per channel; built once.
class ColorTable {
 public:
  /// Builds the table (classes tried in enum order; the first match wins).
  explicit ColorTable(const ColorClasses& classes);

  /// Class of one BGR pixel (pointer to 3 bytes, B first).
  ColorClass Classify(const std::uint8_t* bgr) const {
    return static_cast<ColorClass>(
        lut_[(static_cast<unsigned>(bgr[0] >> 2) << 12) |
             (static_cast<unsigned>(bgr[1] >> 2) << 6) | static_cast<unsigned>(bgr[2] >> 2)]);
  }

  /// Labels every pixel of a CV_8UC3 image (CV_8U result of ColorClass values).
  cv::Mat ClassifyImage(const cv::Mat& bgr) const;

  /// The thresholds the table was built from.
  const ColorClasses& classes() const { return classes_; }

 private:
  ColorClasses classes_;
  std::vector<std::uint8_t> lut_;
};

}  // namespace sb::vision
