#include "match/latency_queue.h"

#include <gtest/gtest.h>

namespace sb::match {
namespace {

TEST(LatencyQueueTest, ValueAppliesAtItsTickAndNotBefore) {
  LatencyQueue<int> q(0);
  q.Push(35, 1);
  q.Push(70, 2);
  EXPECT_EQ(q.At(0), 0);
  EXPECT_EQ(q.At(34), 0);
  EXPECT_EQ(q.At(35), 1);
  EXPECT_EQ(q.At(69), 1);
  EXPECT_EQ(q.At(70), 2);
  EXPECT_EQ(q.At(1000), 2);
  EXPECT_EQ(q.pending(), 0u);
}

TEST(LatencyQueueTest, ZeroLatencyAppliesImmediatelyAndSkipsSuperseded) {
  LatencyQueue<int> q(-1);
  q.Push(10, 5);
  EXPECT_EQ(q.At(10), 5);
  q.Push(20, 6);
  q.Push(20, 7);  // same tick: the later one wins
  EXPECT_EQ(q.At(25), 7);
  EXPECT_THROW(q.Push(5, 8), std::invalid_argument);
  q.Reset(9);
  EXPECT_EQ(q.At(30), 9);
}

}  // namespace
}  // namespace sb::match
