#include "vision/colors.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "common/rng.h"

namespace sb::vision {
namespace {

TEST(ColorsTest, BgrToHsvMatchesOpenCv) {
  Rng rng(7);
  cv::Mat bgr(1, 2000, CV_8UC3);
  for (int i = 0; i < bgr.cols; ++i) {
    bgr.at<cv::Vec3b>(0, i) =
        cv::Vec3b(static_cast<uchar>(rng() % 256), static_cast<uchar>(rng() % 256),
                  static_cast<uchar>(rng() % 256));
  }
  cv::Mat hsv;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  for (int i = 0; i < bgr.cols; ++i) {
    const cv::Vec3b p = bgr.at<cv::Vec3b>(0, i), q = hsv.at<cv::Vec3b>(0, i);
    int h, s, v;
    BgrToHsv(p[0], p[1], p[2], &h, &s, &v);
    EXPECT_LE(std::abs(h - q[0]) % 179, 1) << "pixel " << p;  // 180 wraps to 0
    EXPECT_LE(std::abs(s - q[1]), 1) << "pixel " << p;
    EXPECT_EQ(v, q[2]);
  }
}

struct Swatch {
  cv::Vec3b bgr;
  ColorClass want;
};

// The DESIGN.md palette, bright and dimmed to the vignetted corners (gain 0.7).
TEST(ColorsTest, DefaultPaletteClassifiesUnderBrightnessChanges) {
  const ColorTable table{ColorClasses{}};
  const std::vector<Swatch> swatches = {
      {{0, 120, 255}, ColorClass::kBall},   {{0, 230, 255}, ColorClass::kYellow},
      {{255, 60, 0}, ColorClass::kBlue},    {{0, 0, 230}, ColorClass::kRed},
      {{0, 200, 0}, ColorClass::kGreen},    {{230, 0, 230}, ColorClass::kMagenta},
      {{0, 0, 0}, ColorClass::kNone},       {{255, 255, 255}, ColorClass::kNone},
      {{45, 45, 45}, ColorClass::kNone},    {{90, 90, 90}, ColorClass::kNone},
      {{200, 200, 200}, ColorClass::kNone}, {{60, 60, 60}, ColorClass::kNone}};
  for (const Swatch& s : swatches) {
    for (double gain : {1.0, 0.85, 0.7}) {
      const cv::Vec3b p(cv::saturate_cast<uchar>(s.bgr[0] * gain),
                        cv::saturate_cast<uchar>(s.bgr[1] * gain),
                        cv::saturate_cast<uchar>(s.bgr[2] * gain));
      EXPECT_EQ(table.Classify(p.val), s.want)
          << "pixel " << p << " wants " << ColorClassName(s.want) << " got "
          << ColorClassName(table.Classify(p.val));
    }
  }
}

TEST(ColorsTest, NoisyBlackFieldIsNeverAColour) {
  const ColorTable table{ColorClasses{}};
  Rng rng(3);
  for (int i = 0; i < 20000; ++i) {
    const uchar b = static_cast<uchar>(rng() % 20), g = static_cast<uchar>(rng() % 20),
                r = static_cast<uchar>(rng() % 20);
    const uchar p[3] = {b, g, r};
    EXPECT_EQ(table.Classify(p), ColorClass::kNone);
  }
}

TEST(ColorsTest, TableAgreesWithThresholdsAwayFromBinEdges) {
  const ColorClasses classes;
  const ColorTable table{classes};
  Rng rng(11);
  int agree = 0, total = 0;
  for (int i = 0; i < 20000; ++i) {
    // Bin centres: the table is exact there.
    const int b = static_cast<int>(rng() % 64) * 4 + 2, g = static_cast<int>(rng() % 64) * 4 + 2,
              r = static_cast<int>(rng() % 64) * 4 + 2;
    int h, s, v;
    BgrToHsv(b, g, r, &h, &s, &v);
    ColorClass want = ColorClass::kNone;
    for (int c = 1; c < kNumColorClasses; ++c) {
      if (classes.at(static_cast<ColorClass>(c)).Contains(h, s, v)) {
        want = static_cast<ColorClass>(c);
        break;
      }
    }
    const uchar p[3] = {static_cast<uchar>(b), static_cast<uchar>(g), static_cast<uchar>(r)};
    agree += table.Classify(p) == want;
    ++total;
  }
  EXPECT_EQ(agree, total);
}

TEST(ColorsTest, ValidateNamesTheBadField) {
  ColorClasses c;
  c.green.s_min = 300;
  try {
    c.Validate();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("colors.green.s_min"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ColorTable{c}, std::invalid_argument);
}

TEST(ColorsTest, HueRangeWrapsThroughZero) {
  const HsvRange red{172, 4, 100, 255, 50, 255};
  EXPECT_TRUE(red.Contains(0, 200, 200));
  EXPECT_TRUE(red.Contains(178, 200, 200));
  EXPECT_TRUE(red.Contains(4, 200, 200));
  EXPECT_FALSE(red.Contains(10, 200, 200));
  EXPECT_FALSE(red.Contains(0, 50, 200));
}

}  // namespace
}  // namespace sb::vision
