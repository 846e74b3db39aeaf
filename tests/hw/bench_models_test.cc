// The bench's models: the DC motor reaches its no-load speed with its time constant, friction
// holds it, the quadrature phases step in Gray code, and link faults occur at their rates.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "link_faults.h"
#include "motor_model.h"

namespace smart::bench {
namespace {

TEST(MotorModel, ReachesNoLoadSpeedWithItsTimeConstant) {
  MotorParams p;
  p.no_load_speed = 2.0;
  p.time_constant = 0.01;
  p.friction = 0;
  MotorModel m(p, 100000, 0);
  for (int i = 0; i < 2500; ++i) m.step(1.0, 4e-6);  // 10 ms = one time constant
  EXPECT_NEAR(m.velocity(), 2.0 * (1 - std::exp(-1.0)), 0.02);
  for (int i = 0; i < 25000; ++i) m.step(1.0, 4e-6);
  EXPECT_NEAR(m.velocity(), 2.0, 0.01);
  m.step(-1.0, 4e-6);
  EXPECT_LT(m.velocity(), 2.0);
}

TEST(MotorModel, StaticFrictionHoldsBelowThreshold) {
  MotorParams p;
  p.friction = 0.05;
  MotorModel m(p, 100000, 0);
  for (int i = 0; i < 10000; ++i) m.step(0.04, 4e-6);
  EXPECT_EQ(m.velocity(), 0);
  EXPECT_EQ(m.count(), 0);
  for (int i = 0; i < 10000; ++i) m.step(0.2, 4e-6);
  EXPECT_GT(m.count(), 0);
}

TEST(MotorModel, EndStopsHold) {
  MotorParams p;
  p.upper_stop = 0.01;
  MotorModel m(p, 100000, 0);
  for (int i = 0; i < 100000; ++i) m.step(1.0, 4e-6);
  EXPECT_DOUBLE_EQ(m.angle(), 0.01);
}

TEST(MotorModel, CountsFromTheInitialAngle) {
  MotorParams p;
  MotorModel m(p, 100000, 0.3);
  EXPECT_EQ(m.count(), 0);
  EXPECT_DOUBLE_EQ(m.angle(), 0.3);
}

TEST(MotorModel, QuadratureIsGrayCodeAndALeadsB) {
  int previous = -1;
  for (int64_t c = -8; c <= 8; ++c) {
    const int state = (MotorModel::channelA(c) ? 2 : 0) | (MotorModel::channelB(c) ? 1 : 0);
    if (previous >= 0) {
      EXPECT_EQ(__builtin_popcount(state ^ previous), 1) << "count " << c;
    }
    previous = state;
  }
  EXPECT_FALSE(MotorModel::channelA(0));
  EXPECT_TRUE(MotorModel::channelA(1));  // A rises first going forward
  EXPECT_FALSE(MotorModel::channelB(1));
}

TEST(LinkFaults, BitErrorRateIsMet) {
  LinkFaults link(7);
  link.setBitErrorRate(1e-2);
  for (int i = 0; i < 200000; ++i) link.pass(0x55);
  const double rate = link.counts().bits_flipped / (8.0 * 200000);
  EXPECT_NEAR(rate, 1e-2, 1e-3);
  EXPECT_EQ(link.counts().bytes_out, 200000u);
}

TEST(LinkFaults, DropsAndCuts) {
  LinkFaults link(3);
  link.setDropRate(0.25);
  int delivered = 0;
  for (int i = 0; i < 40000; ++i) delivered += link.pass(0xA5).has_value();
  EXPECT_NEAR(delivered / 40000.0, 0.75, 0.01);
  link.setCut(true);
  EXPECT_FALSE(link.pass(1).has_value());
  EXPECT_EQ(link.counts().bytes_cut, 1u);
  link.setCut(false);
  link.setDropRate(0);
  EXPECT_EQ(link.pass(0x42).value(), 0x42);
}

TEST(LinkFaults, RefusesRatesOutOfRange) {
  LinkFaults link(1);
  EXPECT_THROW(link.setBitErrorRate(0.6), SmartError);
  EXPECT_THROW(link.setDropRate(-0.1), SmartError);
}

}  // namespace
}  // namespace smart::bench
