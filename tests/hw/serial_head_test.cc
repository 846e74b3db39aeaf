// SerialHead through the simavr bench: the tilt sensor calibrates neck_tilt at start, targets
// beyond a limit are refused before anything is sent, a frame costs one exchange (MOVE), a dead
// link ends in a clear SmartError, placeAt() drives to a pose and waits (or says why not), and
// `--cameras sim` (SimStereoSource, as the backend factory gives it) renders at the reported
// angles.
#include "serial_head.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "bench_process.h"
#include "core/error.h"
#include "core/image_io.h"
#include "sim/sim_stereo_source.h"

namespace smart {
namespace {

using std::chrono::milliseconds;
using test::BenchProcess;

SerialHeadOptions optionsFor(const BenchProcess& bench) {
  SerialHeadOptions o;
  o.link.port = bench.pty();
  o.cameras.devices = "none";
  return o;
}

TEST(SerialHeadHil, TiltSensorCalibratesNeckTiltAtStart) {
  BenchProcess bench({"--speed", "1", "--initial-tilt", "0.2"});
  auto head = makeSerialHead(optionsFor(bench));
  const HeadState s = head->read();
  // The ADC has 10 bits: 4.9 mV = 0.005 g, about 0.006 rad near 0.2 rad.
  EXPECT_NEAR(s.angles[1], 0.2, 0.01);
  EXPECT_NEAR(s.tilt_acceleration.x(), -9.81 * std::sin(0.2), 0.1);
  // Holding still at the calibrated angle and moving from there.
  head->write(JointVector(0.05, 0.25, 0.1, -0.1));
  head->wait(0.8);
  const HeadState after = head->read();
  EXPECT_NEAR(after.angles[1], 0.25, 2 * 2 * M_PI / 100000);
  EXPECT_NEAR(after.angles[2], 0.1, 2 * 2 * M_PI / 100000);
}

TEST(SerialHeadHil, TargetsBeyondLimitsAreNeverSent) {
  BenchProcess bench({"--speed", "1"});
  SerialHeadOptions o = optionsFor(bench);
  o.calibrate_from_tilt = false;
  auto head = makeSerialHead(o);
  const JointLimits l = head->limits();
  auto* serial = dynamic_cast<SerialHead*>(head.get());
  ASSERT_NE(serial, nullptr);
  const uint64_t requests = serial->link().stats().requests;
  JointVector beyond(0, 0, l.upper[2] + 0.01, 0);
  EXPECT_THROW(head->write(beyond), SmartError);
  EXPECT_THROW(head->write(JointVector(0, NAN, 0, 0)), SmartError);
  EXPECT_EQ(serial->link().stats().requests, requests);  // nothing went out
  // The firmware refuses too when asked directly (limits enforced in firmware).
  const smart_ack ack = serial->link().setTargets(CountVector(30000, 0, 0, 0));
  EXPECT_EQ(ack.status, SMART_STATUS_BEYOND_LIMIT);
  EXPECT_EQ(ack.rejected_mask, 0x01);
  const smart_state s = serial->link().readState();
  EXPECT_EQ(s.target[0], 0);
  EXPECT_TRUE(s.fault_flags & SMART_FAULT_LIMIT_REJECTED);
  // The limits are the model's ranges to within a count.
  EXPECT_NEAR(l.upper[0], 1.5708, 1e-4);
  EXPECT_NEAR(l.lower[1], -0.6, 1e-4);
}

TEST(SerialHeadHil, AFrameThatGoesStraightOnCostsOneExchange) {
  BenchProcess bench({"--speed", "1"});
  SerialHeadOptions o = optionsFor(bench);
  o.calibrate_from_tilt = false;
  auto head = makeSerialHead(o);
  auto* serial = dynamic_cast<SerialHead*>(head.get());
  ASSERT_NE(serial, nullptr);
  const HeadState before = head->read();
  const uint64_t requests = serial->link().stats().requests;
  head->write(JointVector(0.1, 0, 0.1, -0.1));
  const HeadState next = head->read();  // at once: MOVE's state, no READ_STATE
  EXPECT_EQ(serial->link().stats().requests, requests + 1);
  EXPECT_GE(next.time, before.time);
  // After a pause longer than reuse_state_within the state is asked for afresh, and it is newer.
  head->write(JointVector(0.1, 0, 0.1, -0.1));
  std::this_thread::sleep_for(o.reuse_state_within + milliseconds(20));
  const HeadState fresh = head->read();
  EXPECT_EQ(serial->link().stats().requests, requests + 3);
  EXPECT_GT(fresh.time, next.time);
}

TEST(SerialHeadHil, ADeadLinkEndsInAClearError) {
  BenchProcess bench({"--speed", "1"});
  SerialHeadOptions o = optionsFor(bench);
  o.calibrate_from_tilt = false;
  o.link.retries = 2;
  o.link.give_up = milliseconds(0);  // no outage to ride through: the retries are all
  auto head = makeSerialHead(o);
  bench.command("cut");
  ASSERT_TRUE(
      bench.waitFor([](const std::string& l) { return l.find("link cut") != std::string::npos; },
                    milliseconds(2000)));
  try {
    head->read();
    FAIL() << "read() on a cut link returned";
  } catch (const SmartError& e) {
    EXPECT_NE(std::string(e.what()).find("no reply to READ_STATE"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("3 tries"), std::string::npos) << e.what();
  }
  auto* serial = dynamic_cast<SerialHead*>(head.get());
  EXPECT_EQ(serial->link().stats().resends, 2u);
}

TEST(SerialHeadHil, PlaceAtDrivesThereAndWaitsUntilAtRest) {
  BenchProcess bench({"--speed", "1"});
  SerialHeadOptions o = optionsFor(bench);
  o.calibrate_from_tilt = false;
  auto head = makeSerialHead(o);
  const JointVector q(0.1, 0.05, -0.05, 0.05);
  head->placeAt(q);
  const HeadState s = head->read();
  EXPECT_LT((s.angles - q).cwiseAbs().maxCoeff(), o.place_tolerance);
  EXPECT_LT(s.velocities.cwiseAbs().maxCoeff(), o.place_speed);
}

TEST(SerialHeadHil, PlaceAtThatTimesOutNamesTheJoint) {
  BenchProcess bench({"--speed", "1"});
  SerialHeadOptions o = optionsFor(bench);
  o.calibrate_from_tilt = false;
  o.place_timeout = milliseconds(30);  // far less than a 0.6 rad turn of the neck takes
  auto head = makeSerialHead(o);
  try {
    head->placeAt(JointVector(0.6, 0, 0, 0));
    FAIL() << "no SmartError";
  } catch (const SmartError& e) {
    EXPECT_NE(std::string(e.what()).find("did not come to rest"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("neck_pan"), std::string::npos) << e.what();
  }
}

TEST(SerialHeadHil, SimCamerasRenderAtTheReportedAngles) {
  BenchProcess bench({"--speed", "1"});
  SerialHeadOptions o = optionsFor(bench);
  o.calibrate_from_tilt = false;
  auto head = std::make_unique<SerialHead>(
      o, std::make_unique<SimStereoSource>(projectDataDir() / "scenes" / "table_top.xml", 320, 240,
                                           o.baseline));
  head->write(JointVector(0.2, 0, 0, 0));
  head->wait(0.8);
  const HeadState s = head->read();
  StereoFrame frame;
  head->grab(frame);
  ASSERT_EQ(frame.left.color.cols, 320);
  ASSERT_EQ(frame.right.color.rows, 240);
  // The left camera looks along the neck's pan: its optical axis (camera z) is turned by 0.2 rad.
  const Eigen::Vector3d axis = frame.left.world_T_camera.linear().col(2);
  EXPECT_NEAR(std::atan2(axis.y(), axis.x()), s.angles[0], 1e-3);
  EXPECT_NEAR(s.angles[0], 0.2, 1e-3);
}

}  // namespace
}  // namespace smart
