#pragma once
// Colour classes for the ball and the robot patches. Thresholds live in HSV
// (OpenCV 8-bit ranges: h 0..180, s and v 0..255): hue survives the brightness
// changes of vignetting and flicker that move every RGB channel at once. A
// 64^3 lookup table on quantised BGR makes classification one memory read.

#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "common/types.h"

namespace sb::vision {

/// What a pixel can be: 0 for none, else 1 + the index of its class in
/// ColorClasses::classes (at most kMaxColorClasses, so a class mask fits 32 bits).
using ColorClass = std::uint8_t;

/// The class of pixels no class claims.
inline constexpr ColorClass kNoClass = 0;

/// Most classes one table holds (class ids 1..31).
inline constexpr int kMaxColorClasses = 31;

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

/// A class trained from pixel samples: a colour belongs when it points within
/// max_angle_deg of some sample's colour (the angle between BGR vectors measures hue
/// and saturation, not brightness) and its brightness (largest channel) is within
/// [0.4, 2.5] x that sample's, so vignetting and a darker room keep it.
struct ColorSampleModel {
  std::vector<cv::Vec3b> samples;  ///< BGR
  double max_angle_deg = 6.0;      ///< colour-direction tolerance
  /// Exact equality.
  bool operator==(const ColorSampleModel&) const = default;
};

/// One named class: defined by HSV boxes (a pixel belongs when its HSV lies in any
/// of them) or by a sample model; exactly one of the two.
struct NamedColorClass {
  std::string name;              ///< e.g. "ball", "yellow", "cyan"
  std::vector<HsvRange> ranges;  ///< union of HSV boxes
  ColorSampleModel model;        ///< used when it has samples (then no ranges)
  /// Exact equality.
  bool operator==(const NamedColorClass&) const = default;
};

/// The built-in classes, tuned to the renderer's default palette (docs/paper-notes.md,
/// conventions): ball orange RGB 255,120,0 -> h 14; yellow 255,230,0 -> 27; blue 0,60,255 -> 113;
/// red 230,0,0 -> 0; green 0,200,0 -> 60; magenta 230,0,230 -> 150; cyan 0,220,220
/// -> 90; and three pale colours told apart from their saturated hues by
/// saturation, which vignetting, flicker and blur into the black top all keep:
/// pink 255,150,200 (h 166, s 105), sky_blue 120,200,255 (h 102, s 135),
/// light_green 140,255,140 (h 60, s 115).
std::vector<NamedColorClass> DefaultColorClasses();

/// Thresholds of every class, by name. "ball", "yellow" and "blue" must exist;
/// patterns name the rest. Earlier classes win where ranges overlap.
struct ColorClasses {
  std::vector<NamedColorClass> classes = DefaultColorClasses();  ///< id = index + 1

  /// Id of the class `name`, or kNoClass.
  ColorClass Find(std::string_view name) const;
  /// Id of the class `name`; std::invalid_argument naming `needed_by` when absent.
  ColorClass Require(std::string_view name, const std::string& needed_by) const;
  /// Name of class `c` ("none" for kNoClass).
  const std::string& Name(ColorClass c) const;
  /// The class `name`, or null.
  const NamedColorClass* Get(std::string_view name) const;
  /// Replaces the definition of `name` by HSV boxes, appending the class when new.
  void Set(const std::string& name, std::vector<HsvRange> ranges);
  /// Replaces the definition of `name` by a sample model, appending the class when new.
  void SetModel(const std::string& name, ColorSampleModel model);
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
  /// Builds the table (classes tried in order; the first match wins).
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
