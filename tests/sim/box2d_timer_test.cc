// sim/sim.cc replaces Box2D's profiling timer (b2Timer) with one that never reads
// the clock. These tests fail if the replacement is not the one Box2D calls (the
// library's own b2Timer would report elapsed time and fill the step profile).
#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace {

TEST(Box2dTimer, ReadsNoClock) {
  b2Timer timer;
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_EQ(timer.GetMilliseconds(), 0.0f);
}

TEST(Box2dTimer, StepProfileStaysZeroInsideTheLibrary) {
  // A world with contacts, so Step runs collide, solve and the island timers.
  b2World world(b2Vec2(0.0f, 0.0f));
  b2BodyDef def;
  def.type = b2_dynamicBody;
  b2PolygonShape box;
  box.SetAsBox(1.0f, 1.0f);
  for (int i = 0; i < 4; ++i) {
    def.position.Set(1.5f * static_cast<float>(i), 0.0f);
    def.linearVelocity.Set(i % 2 == 0 ? 5.0f : -5.0f, 0.0f);
    world.CreateBody(&def)->CreateFixture(&box, 1.0f);
  }
  float total = 0.0f;
  for (int i = 0; i < 200; ++i) {
    world.Step(0.001f, 3, 2);
    const b2Profile& p = world.GetProfile();
    total += p.step + p.collide + p.solve + p.solveInit + p.solveVelocity + p.solvePosition +
             p.broadphase + p.solveTOI;
  }
  EXPECT_EQ(total, 0.0f) << "Box2D's own b2Timer is in use: the clock is read every step";
  // The sim itself still moves (the replacement changed no physics).
  EXPECT_GT(world.GetContactCount(), 0);
}

}  // namespace
