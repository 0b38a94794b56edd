#pragma once
// Colour classes learned from labelled pixels of a real frame: each class's HSV
// box is the smallest hue arc and the saturation / value spread of its samples,
// widened by margins (few samples underestimate the spread), then every sample is
// classified with the resulting table to report how well the classes separate.

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "vision/colors.h"

namespace sb::vision {

/// Labelled pixels of one class: single pixels and rectangles, in image pixels.
struct ClassSamples {
  std::string name;             ///< colour-class name (new or one of `base`'s)
  std::vector<cv::Rect> areas;  ///< a point is a 1 x 1 rectangle
};

/// What one learned class looks like, and how its samples classify.
struct LearnedClass {
  std::string name;      ///< class name
  HsvRange range;        ///< the learned box (kBox), or the samples' own spread (kSamples)
  int pixels = 0;        ///< sample pixels
  int as_self = 0;       ///< of them, classified as this class by the learned table
  std::string confused;  ///< the class most of the others went to ("" when none)
  int as_confused = 0;   ///< how many went there
  int span_x_px = 0;     ///< columns the sample pixels span (bounding box width)
  int span_y_px = 0;     ///< rows the sample pixels span (bounding box height)
};

/// Fewer sample pixels than this underestimate a class's spread (the margins assume more).
inline constexpr int kMinClassSamples = 20;
/// Samples spanning fewer pixels than this across x or y see one spot of the colour:
/// not its shading, vignetting or the blur at its edges.
inline constexpr int kMinSampleSpanPx = 3;

/// Why a class's samples may not show its spread ("only 9 samples (fewer than 20)", ...);
/// empty when they are enough.
std::vector<std::string> SamplingWarnings(const LearnedClass& l);

/// Two learned classes whose boxes share colours.
struct ClassOverlap {
  std::string a, b;   ///< the classes
  double shared = 0;  ///< fraction of the smaller box's HSV volume both boxes hold
  int a_in_b = 0;     ///< samples of a inside b's box
  int b_in_a = 0;     ///< samples of b inside a's box
};

/// The learned classes, their report and the overlaps.
struct ColorLearning {
  ColorClasses classes;                ///< `base` with every learned class replaced or added
  std::vector<LearnedClass> learned;   ///< in the samples' order
  std::vector<ClassOverlap> overlaps;  ///< pairs of learned classes whose boxes meet
};

/// What a learned class is.
enum class LearnedModel : std::uint8_t {
  kBox,      ///< one HSV box around the samples, with margins
  kSamples,  ///< the sample colours themselves (ColorSampleModel)
};

/// Learns one class per sampled name from a CV_8UC3 frame. Throws
/// std::invalid_argument for an empty class, a rectangle off the image, or a
/// result the table cannot hold (e.g. more than 31 classes).
ColorLearning LearnColorClasses(const cv::Mat& bgr, const std::vector<ClassSamples>& samples,
                                const ColorClasses& base = ColorClasses{},
                                LearnedModel model = LearnedModel::kBox);

}  // namespace sb::vision
