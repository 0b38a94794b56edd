#include "common/pattern.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "common/angle.h"

namespace sb {
namespace {

// The message of the refusal, or "" when the pattern is accepted.
std::string Refusal(const RobotPattern& p) {
  try {
    p.Validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

PatternShape Circle(double d, Vec2 at, std::string color) {
  return {ShapeKind::kCircle, d, d, at, 0, std::move(color)};
}

TEST(PatternTest, ShapesContainTheirPointsOnly) {
  const PatternShape sq{ShapeKind::kRect, 0.03, 0.01, {0.01, 0}, 0, "red"};
  EXPECT_TRUE(sq.Contains(0.024, 0.004));
  EXPECT_FALSE(sq.Contains(0.024, 0.006));
  EXPECT_NEAR(sq.Area(), 3e-4, 1e-12);
  EXPECT_DOUBLE_EQ(sq.MinorExtent(), 0.01);
  // Turned by 90 deg the long side lies along y.
  PatternShape turned = sq;
  turned.rotation_deg = 90;
  EXPECT_TRUE(turned.Contains(0.01, 0.014));
  EXPECT_FALSE(turned.Contains(0.024, 0.0));
  const PatternShape c = Circle(0.02, {0, 0}, "red");
  EXPECT_TRUE(c.Contains(0.007, 0.007));
  EXPECT_FALSE(c.Contains(0.0075, 0.0075));
  EXPECT_NEAR(c.Area(), kPi * 1e-4, 1e-12);
}

TEST(PatternTest, DefaultIsValidAndNamesItsColours) {
  const RobotPattern p;
  EXPECT_EQ(Refusal(p), "");
  EXPECT_EQ(IdColors(p), (std::vector<std::string>{"red", "green", "magenta"}));
}

TEST(PatternTest, RefusesShapesOffTheTopOrOverlapping) {
  RobotPattern p;
  p.ids[1][0].offset = {0.03, 0};  // reaches x = 45 mm on a 37.5 mm half side
  EXPECT_NE(Refusal(p).find("ids.1[0]: leaves the robot top"), std::string::npos) << Refusal(p);
  p = RobotPattern{};
  p.ids[2][0].offset = {-0.005, 0};  // onto the team square
  EXPECT_NE(Refusal(p).find("ids.2[0]: overlaps team"), std::string::npos) << Refusal(p);
  p = RobotPattern{};
  p.ids[0].push_back({ShapeKind::kRect, 0.01, 0.01, {0.0, 0.03}, 0, "red"});
  p.ids[0][0].width_m = 0.04;  // 1 mm from the second red square
  p.ids[0][0].offset = {0.0175, 0.004};
  EXPECT_NE(Refusal(p).find("of the same colour"), std::string::npos) << Refusal(p);
  p = RobotPattern{};
  p.ids[0][0].color = "yellow";
  EXPECT_NE(Refusal(p).find("ids.0[0].color"), std::string::npos) << Refusal(p);
}

TEST(PatternTest, RefusesTwoIdsThatLookAlikeNamingBoth) {
  RobotPattern p;
  p.ids[2] = p.ids[0];
  EXPECT_NE(Refusal(p).find("ids 0 and 2 cannot be told apart"), std::string::npos) << Refusal(p);
  // Same colours, but id 1 is id 0 turned by 90 deg about the team circle: the
  // detector could not tell a turned robot 0 from robot 1.
  RobotPattern q;
  q.team = Circle(0.025, {0, 0}, "");
  q.ids[0] = {Circle(0.015, {0.025, 0}, "red"), Circle(0.015, {0, 0.025}, "green")};
  q.ids[1] = {Circle(0.015, {0, 0.025}, "red"), Circle(0.015, {-0.025, 0}, "green")};
  q.ids[2] = {Circle(0.015, {0.025, 0}, "cyan"), Circle(0.015, {0, 0.025}, "cyan")};
  EXPECT_NE(Refusal(q).find("ids 0 and 1 cannot be told apart: id 0 turned by 90 deg"),
            std::string::npos)
      << Refusal(q);
  // A part of another id: id 0's one shape is among id 1's.
  RobotPattern r;
  r.ids[1].push_back({ShapeKind::kRect, 0.01, 0.01, {0.0, 0.03}, 0, "green"});
  r.ids[1][0].color = "red";
  EXPECT_NE(Refusal(r).find("id 0's shapes are a part of id 1's"), std::string::npos) << Refusal(r);
}

TEST(PatternTest, RefusesAPatternWhoseHeadingIsAmbiguous) {
  // Two red circles opposite each other around a central team circle: a half turn
  // gives the same picture.
  RobotPattern p;
  p.team = Circle(0.02, {0, 0}, "");
  p.ids[0] = {Circle(0.012, {0.024, 0}, "red"), Circle(0.012, {-0.024, 0}, "red")};
  p.ids[1] = {Circle(0.012, {0.024, 0}, "green"), Circle(0.012, {-0.024, 0}, "red")};
  p.ids[2] = {Circle(0.012, {0.024, 0}, "cyan"), Circle(0.012, {-0.024, 0}, "red")};
  const std::string why = Refusal(p);
  EXPECT_NE(why.find("ids.0: heading ambiguous"), std::string::npos) << why;
  EXPECT_NE(why.find("180 deg"), std::string::npos) << why;
  // Breaking the symmetry with a colour makes it valid.
  p.ids[0][1].color = "magenta";
  EXPECT_EQ(Refusal(p), "");
}

TEST(PatternTest, MatchUnderRotationFindsTheTurn) {
  const std::vector<PatternPoint> a = {{"red", {0.03, 0}}, {"green", {0.03, 0.02}}};
  std::vector<PatternPoint> b;
  const double t = DegToRad(37);
  for (const PatternPoint& p : a) {
    b.push_back({p.color,
                 {std::cos(t) * p.rel.x - std::sin(t) * p.rel.y,
                  std::sin(t) * p.rel.x + std::cos(t) * p.rel.y}});
  }
  double turn = 0;
  ASSERT_TRUE(MatchUnderRotation(a, b, 1e-4, false, &turn));
  EXPECT_NEAR(RadToDeg(turn), 37, 1e-9);
  b[1].color = "cyan";
  EXPECT_FALSE(MatchUnderRotation(a, b, 1e-4, false, &turn));
}

}  // namespace
}  // namespace sb
