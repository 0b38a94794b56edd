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
  const char* want;
};

// The renderer's default class colours, bright and dimmed to the vignetted corners
// (gain 0.7); the scene's greys, black and white are no class.
TEST(ColorsTest, DefaultPaletteClassifiesUnderBrightnessChanges) {
  const ColorClasses classes;
  const ColorTable table{classes};
  const std::vector<Swatch> swatches = {
      {{0, 120, 255}, "ball"},       {{0, 230, 255}, "yellow"},
      {{255, 60, 0}, "blue"},        {{0, 0, 230}, "red"},
      {{0, 200, 0}, "green"},        {{230, 0, 230}, "magenta"},
      {{220, 220, 0}, "cyan"},       {{200, 150, 255}, "pink"},
      {{255, 200, 130}, "sky_blue"}, {{140, 255, 140}, "light_green"},
      {{0, 0, 0}, "none"},           {{255, 255, 255}, "none"},
      {{45, 45, 45}, "none"},        {{90, 90, 90}, "none"},
      {{200, 200, 200}, "none"},     {{60, 60, 60}, "none"}};
  for (const Swatch& s : swatches) {
    for (double gain : {1.0, 0.85, 0.7}) {
      const cv::Vec3b p(cv::saturate_cast<uchar>(s.bgr[0] * gain),
                        cv::saturate_cast<uchar>(s.bgr[1] * gain),
                        cv::saturate_cast<uchar>(s.bgr[2] * gain));
      EXPECT_EQ(classes.Name(table.Classify(p.val)), s.want) << "pixel " << p << " gain " << gain;
    }
  }
}

TEST(ColorsTest, AtLeastEightNamedClassesAndTheRequiredOnes) {
  const ColorClasses c;
  EXPECT_GE(c.classes.size(), 8u);
  EXPECT_EQ(c.Find("ball"), 1);
  EXPECT_NE(c.Find("yellow"), kNoClass);
  EXPECT_NE(c.Find("blue"), kNoClass);
  EXPECT_EQ(c.Find("teal"), kNoClass);
  EXPECT_EQ(c.Name(kNoClass), "none");
  ColorClasses no_ball;
  no_ball.classes.erase(no_ball.classes.begin());
  EXPECT_THROW(no_ball.Validate(), std::invalid_argument);
  ColorClasses twice;
  twice.classes.push_back(twice.classes.front());
  EXPECT_THROW(twice.Validate(), std::invalid_argument);
  try {
    (void)c.Require("teal", "pattern x");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pattern x: no colour class 'teal'"), std::string::npos);
  }
}

// A class added by name, with a union of two boxes, claims exactly its boxes.
TEST(ColorsTest, AddedClassWithTwoRangesClassifiesBoth) {
  ColorClasses c;
  c.Set("teal_or_white", {{84, 96, 60, 140, 60, 255}, {0, 180, 0, 20, 230, 255}});
  const ColorTable table{c};
  const ColorClass id = c.Find("teal_or_white");
  ASSERT_NE(id, kNoClass);
  const uchar white[3] = {250, 250, 250}, pale_teal[3] = {200, 200, 100}, black[3] = {0, 0, 0};
  EXPECT_EQ(table.Classify(white), id);
  EXPECT_EQ(table.Classify(pale_teal), id);
  EXPECT_EQ(table.Classify(black), kNoClass);
  // More than 31 classes do not fit a 32-bit class mask.
  ColorClasses many;
  for (int i = 0; i < 30; ++i) many.Set("c" + std::to_string(i), {{0, 1, 0, 1, 0, 1}});
  EXPECT_THROW(many.Validate(), std::invalid_argument);
}

// A class trained from samples keeps its colour under a gain change, and not others.
TEST(ColorsTest, SampleModelClassifiesTheSampledColourAtAnyBrightness) {
  ColorClasses c;
  ColorSampleModel m;
  m.samples = {{100, 150, 200}, {95, 145, 195}};  // a tan no built-in class claims, BGR
  c.SetModel("tan", m);
  ASSERT_NO_THROW(c.Validate());
  const ColorTable table{c};
  const ColorClass id = c.Find("tan");
  for (const double gain : {1.2, 1.0, 0.7, 0.5}) {
    const uchar p[3] = {static_cast<uchar>(98 * gain), static_cast<uchar>(148 * gain),
                        static_cast<uchar>(198 * gain)};
    EXPECT_EQ(table.Classify(p), id) << gain;
  }
  const uchar dim[3] = {19, 29, 39};       // a fifth of the brightness: too dark
  const uchar magenta[3] = {230, 0, 230};  // another direction
  const uchar grey[3] = {120, 120, 120};
  EXPECT_NE(table.Classify(dim), id);
  EXPECT_EQ(c.Name(table.Classify(magenta)), "magenta");
  EXPECT_NE(table.Classify(grey), id);
  ColorClasses both = c;
  both.classes.back().ranges = {{0, 10, 0, 255, 0, 255}};
  EXPECT_THROW(both.Validate(), std::invalid_argument);  // boxes or samples, not both
}

TEST(ColorsTest, NoisyBlackFieldIsNeverAColour) {
  const ColorTable table{ColorClasses{}};
  Rng rng(3);
  for (int i = 0; i < 20000; ++i) {
    const uchar b = static_cast<uchar>(rng() % 20), g = static_cast<uchar>(rng() % 20),
                r = static_cast<uchar>(rng() % 20);
    const uchar p[3] = {b, g, r};
    EXPECT_EQ(table.Classify(p), kNoClass);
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
    ColorClass want = kNoClass;
    for (size_t c = 0; c < classes.classes.size() && want == kNoClass; ++c) {
      for (const HsvRange& range : classes.classes[c].ranges) {
        if (range.Contains(h, s, v)) want = static_cast<ColorClass>(c + 1);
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
  c.classes[static_cast<size_t>(c.Find("green") - 1)].ranges[0].s_min = 300;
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
