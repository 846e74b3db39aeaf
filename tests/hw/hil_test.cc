// Hardware-in-the-loop: the real firmware ELF in the simavr bench, driven over its pty by the
// real SerialLink. Ping; all four joints reach their targets; the watchdog stops the motors
// after a cut link; bit flips never make the firmware execute a target that was not sent.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>
#include <sstream>
#include <thread>
#include <vector>

#include "bench_process.h"
#include "core/error.h"
#include "serial_link.h"
#include "smart_head_constants.h"

namespace smart {
namespace {

using std::chrono::milliseconds;
using test::BenchProcess;

SerialLinkOptions linkTo(const BenchProcess& bench, int retries = 3) {
  SerialLinkOptions o;
  o.port = bench.pty();
  o.retries = retries;
  return o;
}

// Counts the bench reports for the physical joints ("status ... counts=a,b,c,d ...").
CountVector physicalCounts(BenchProcess& bench) {
  bench.command("status");
  const auto line =
      bench.waitFor([](const std::string& l) { return l.find(" status ") != std::string::npos; },
                    milliseconds(2000));
  if (!line) throw SmartError("bench gave no status");
  const size_t at = line->find("counts=") + 7;
  std::istringstream in(line->substr(at, line->find(' ', at) - at));
  CountVector c;
  char comma;
  in >> c[0] >> comma >> c[1] >> comma >> c[2] >> comma >> c[3];
  return c;
}

bool reached(const smart_state& s, const CountVector& target, int tolerance) {
  for (int j = 0; j < 4; ++j)
    if (std::abs(s.position[j] - target[j]) > tolerance) return false;
  return true;
}

TEST(Hil, Ping) {
  BenchProcess bench({"--speed", "1"});
  SerialLink link(linkTo(bench));
  const smart_pong pong = link.ping();
  EXPECT_EQ(pong.status, SMART_STATUS_OK);
  EXPECT_EQ(pong.protocol_version, SMART_PROTOCOL_VERSION);
  EXPECT_EQ(pong.joints, 4);
  EXPECT_EQ(pong.counts_per_rev, static_cast<uint32_t>(SMART_HEAD_COUNTS_PER_REV));
  EXPECT_EQ(pong.baud, 57600u);
  const uint32_t t0 = link.readState().uptime_ms;
  std::this_thread::sleep_for(milliseconds(100));
  EXPECT_GT(link.readState().uptime_ms, t0 + 50);  // the firmware's clock runs
}

// The link runs at the firmware's baud rate: a READ_STATE round trip takes, on the firmware's
// own clock, about the time its bytes take on the wire (10 bits each, 8N1). simavr 1.6 once ran
// it at half the rate (U2X set after the divisor), which made every control frame 20 ms longer.
TEST(Hil, StateRoundTripTakesTheTimeOfItsBytesAtTheBaudRate) {
  BenchProcess bench({"--speed", "1"});
  SerialLink link(linkTo(bench));
  link.ping();
  std::vector<uint32_t> uptimes;
  for (int i = 0; i < 21; ++i) uptimes.push_back(link.readState().uptime_ms);
  std::vector<double> trips;
  for (size_t i = 1; i < uptimes.size(); ++i) trips.push_back(uptimes[i] - uptimes[i - 1]);
  std::nth_element(trips.begin(), trips.begin() + trips.size() / 2, trips.end());
  const double median_ms = trips[trips.size() / 2];
  const double wire_ms = 1000.0 * 10 *
                         (SMART_HEADER_SIZE + SMART_CRC_SIZE +                      // request
                          SMART_HEADER_SIZE + SMART_STATE_SIZE + SMART_CRC_SIZE) /  // reply
                         57600;
  std::printf(
      "READ_STATE round trip: median %.1f ms on the firmware's clock, %.1f ms on the wire\n",
      median_ms, wire_ms);
  EXPECT_GE(median_ms, wire_ms - 1);
  EXPECT_LE(median_ms, 1.5 * wire_ms) << "the link is slower than its baud rate";
}

TEST(Hil, AllFourJointsReachTargetsWithinTwoCountsInUnderOneSecond) {
  BenchProcess bench({"--speed", "1"});
  SerialLink link(linkTo(bench));
  link.ping();
  const CountVector target(4000, 2500, 5000, -5000);  // 0.25, 0.16, 0.31, -0.31 rad
  ASSERT_EQ(link.setTargets(target).status, SMART_STATUS_OK);
  const uint32_t start_ms = link.readState().uptime_ms;
  smart_state s{};
  uint32_t reached_ms = 0;
  while (true) {
    s = link.readState();
    if (reached(s, target, 2)) {
      reached_ms = s.uptime_ms;
      break;
    }
    ASSERT_LT(s.uptime_ms - start_ms, 3000u) << "targets not reached in 3 s";
  }
  const double seconds = (reached_ms - start_ms) / 1000.0;
  RecordProperty("reach_time_s", std::to_string(seconds));
  EXPECT_LT(seconds, 1.0);
  // They stay there (a pause shorter than the 250 ms link watchdog), and the encoders agree
  // with the simulated shafts.
  std::this_thread::sleep_for(milliseconds(150));
  s = link.readState();
  EXPECT_TRUE(reached(s, target, 2));
  const CountVector physical = physicalCounts(bench);
  for (int j = 0; j < 4; ++j) EXPECT_NEAR(physical[j], target[j], 2) << "joint " << j;
  EXPECT_EQ(s.fault_flags & (SMART_FAULT_ENCODER | SMART_FAULT_WATCHDOG), 0);
}

TEST(Hil, MoveSetsTheTargetsAndRepliesWithTheStateOfThatMoment) {
  BenchProcess bench({"--speed", "1"});
  SerialLink link(linkTo(bench));
  link.ping();
  const CountVector target(3000, -2000, 4000, -4000);
  smart_motion m = link.move(target);
  ASSERT_EQ(m.status, SMART_STATUS_OK);
  const smart_state before = link.readState();
  EXPECT_EQ(0, std::memcmp(before.target, target.data(), sizeof before.target))
      << "MOVE's targets are the ones executed";
  EXPECT_GE(before.uptime_ms, m.uptime_ms);
  // Repeated, as a control loop does, until there: each reply's positions are those a
  // READ_STATE would have read at that moment (the joints move on in between).
  auto there = [&](const smart_motion& r) {
    for (int j = 0; j < 4; ++j)
      if (std::abs(r.position[j] - target[j]) > 2) return false;
    return true;
  };
  for (int i = 0; i < 200 && !there(m); ++i) {
    m = link.move(target);
    const smart_state s = link.readState();
    const int64_t dt_ms = static_cast<int64_t>(s.uptime_ms) - m.uptime_ms;
    ASSERT_GE(dt_ms, 0);
    for (int j = 0; j < 4; ++j) {
      const int64_t travel = (std::abs(int64_t{s.velocity[j]}) + std::abs(int64_t{m.velocity[j]})) *
                             (dt_ms + 10) / 1000;
      EXPECT_LE(std::abs(int64_t{s.position[j]} - m.position[j]), travel + 4) << "joint " << j;
    }
  }
  EXPECT_TRUE(there(m)) << "MOVE repeated did not bring the joints to their targets";
  // Beyond a limit: refused, named, nothing moves.
  const smart_motion refused = link.move(CountVector(30000, 0, 0, 0));
  EXPECT_EQ(refused.status, SMART_STATUS_BEYOND_LIMIT);
  EXPECT_EQ(refused.rejected_mask, 0x01);
  EXPECT_EQ(0, std::memcmp(link.readState().target, target.data(), sizeof before.target));
}

// x2 decoding: only channel A's interrupts run (B's stay masked), yet the firmware counts every
// shaft count: odd targets are reached and the firmware's counts equal the shafts' exactly.
TEST(Hil, EncodersCountEveryShaftCountWithInterruptsOnChannelAOnly) {
  BenchProcess bench({"--speed", "1"});
  SerialLink link(linkTo(bench));
  link.ping();
  bench.command("profile");  // starts the interrupt profile from here
  ASSERT_TRUE(
      bench.waitFor([](const std::string& l) { return l.find(" profile ") != std::string::npos; },
                    milliseconds(2000)));
  const CountVector target(3001, -2501, 4999, -3);
  ASSERT_EQ(link.setTargets(target).status, SMART_STATUS_OK);
  // Counting only A's edges by 2 would never report an odd count: each joint must be seen
  // exactly at its odd target.
  bool seen[4] = {false, false, false, false};
  const uint32_t start_ms = link.readState().uptime_ms;
  smart_state s{};
  while (!(seen[0] && seen[1] && seen[2] && seen[3])) {
    s = link.readState();
    for (int j = 0; j < 4; ++j) seen[j] = seen[j] || s.position[j] == target[j];
    ASSERT_LT(s.uptime_ms - start_ms, 3000u)
        << "seen exactly at the target: " << seen[0] << seen[1] << seen[2] << seen[3];
  }
  // The firmware's counts against the shafts' (neck_tilt may dither by a count under gravity
  // between the two reads).
  std::this_thread::sleep_for(milliseconds(100));
  const CountVector physical = physicalCounts(bench);
  const smart_state after = link.readState();
  for (int j = 0; j < 4; ++j) EXPECT_NEAR(after.position[j], physical[j], 1) << "joint " << j;
  EXPECT_EQ(after.fault_flags & SMART_FAULT_ENCODER, 0);
  bench.command("profile");
  const auto profile =
      bench.waitFor([](const std::string& l) { return l.find(" profile ") != std::string::npos; },
                    milliseconds(2000));
  ASSERT_TRUE(profile);
  RecordProperty("profile", *profile);
  for (const char* a : {" INT0=", " INT2=", " INT4=", " INT6="})
    EXPECT_NE(profile->find(a), std::string::npos) << a << " never ran: " << *profile;
  for (const char* b : {" INT1=", " INT3=", " INT5=", " INT7="})
    EXPECT_EQ(profile->find(b), std::string::npos) << b << " (channel B) ran: " << *profile;
}

TEST(Hil, WatchdogStopsTheMotorsWithin300msOfACutLink) {
  BenchProcess bench({"--speed", "1"});
  SerialLink link(linkTo(bench));
  link.ping();
  const CountVector far(20000, 0, 10000, -10000);  // 1.1 s of travel for neck_pan
  ASSERT_EQ(link.setTargets(far).status, SMART_STATUS_OK);
  smart_state s{};
  do {
    s = link.readState();
  } while (s.velocity[0] < 5000);
  bench.command("cut");
  const auto cut =
      bench.waitFor([](const std::string& l) { return l.find("link cut") != std::string::npos; },
                    milliseconds(2000));
  ASSERT_TRUE(cut);
  const auto idle =
      bench.waitFor([](const std::string& l) { return l.find("motors idle") != std::string::npos; },
                    milliseconds(3000));
  ASSERT_TRUE(idle) << "the motors never stopped";
  const double delay = BenchProcess::timeOf(*idle) - BenchProcess::timeOf(*cut);
  RecordProperty("stop_delay_s", std::to_string(delay));
  EXPECT_LE(delay, 0.300);
  // The 250 ms run from the last frame that arrived, a poll or two before the cut.
  EXPECT_GE(delay, 0.150);
  bench.command("restore");
  s = link.readState();
  EXPECT_TRUE(s.fault_flags & SMART_FAULT_WATCHDOG);
  EXPECT_TRUE(s.fault_flags & SMART_FAULT_STOPPED);
  EXPECT_LT(s.position[0], 19000);  // stopped on the way, not at the target
  // Undriven, the joint coasts to rest within a few motor time constants; then it stays.
  std::this_thread::sleep_for(milliseconds(150));
  const int32_t stopped_at = link.readState().position[0];
  std::this_thread::sleep_for(milliseconds(150));
  EXPECT_NEAR(link.readState().position[0], stopped_at, 5);
  // New targets bring it back to life.
  ASSERT_EQ(link.setTargets(CountVector(0, 0, 0, 0)).status, SMART_STATUS_OK);
  EXPECT_EQ(link.readState().fault_flags & SMART_FAULT_WATCHDOG, 0);
}

TEST(Hil, BitFlipsAtOnePerThousandNeverExecuteAWrongTarget) {
  BenchProcess bench({"--speed", "1", "--bit-error-rate", "1e-3", "--seed", "11"});
  SerialLink link(linkTo(bench, 12));  // a 66-byte reply is hit 4 times in 10: retry a lot
  link.ping();
  std::mt19937 rng(5);
  const long lower[4] = SMART_HEAD_LOWER_LIMIT_COUNTS;
  const long upper[4] = SMART_HEAD_UPPER_LIMIT_COUNTS;
  std::vector<CountVector> sent = {CountVector::Zero()};
  int states = 0, watchdog_stops = 0;
  // Executing a target that was sent is right; so is holding still after the link watchdog
  // fired (four lost tries in a row outlast its 250 ms): motors off, target := position.
  auto check = [&](const smart_state& s) {
    ++states;
    const CountVector executing(s.target[0], s.target[1], s.target[2], s.target[3]);
    if (s.fault_flags & SMART_FAULT_STOPPED) {
      EXPECT_TRUE(s.fault_flags & SMART_FAULT_WATCHDOG) << "stopped, but not by the watchdog";
      ++watchdog_stops;
      return;
    }
    EXPECT_TRUE(std::find(sent.begin(), sent.end(), executing) != sent.end())
        << "the firmware executes " << executing.transpose() << ", which was never sent";
  };
  for (int round = 0; round < 12; ++round) {
    CountVector t;
    for (int j = 0; j < 4; ++j)
      t[j] = std::uniform_int_distribution<int32_t>(lower[j] / 4, upper[j] / 4)(rng);
    sent.push_back(t);
    ASSERT_EQ(link.setTargets(t).status, SMART_STATUS_OK);
    for (int i = 0; i < 6; ++i) check(link.readState());
  }
  // The loop still works: the last target is reached (sent again after a watchdog stop, as a
  // controller would).
  const CountVector last = sent.back();
  smart_state s{};
  const uint32_t start = link.readState().uptime_ms;
  do {
    s = link.readState();
    check(s);
    if (s.fault_flags & SMART_FAULT_STOPPED) {
      ASSERT_EQ(link.setTargets(last).status, SMART_STATUS_OK);
    }
    ASSERT_LT(s.uptime_ms - start, 3000u);
  } while (!reached(s, last, 2));
  RecordProperty("watchdog_stops", std::to_string(watchdog_stops));
  // Faults really happened, and both parsers dropped frames.
  bench.command("stats");
  const auto stats =
      bench.waitFor([](const std::string& l) { return l.find(" stats ") != std::string::npos; },
                    milliseconds(2000));
  ASSERT_TRUE(stats);
  const SerialLinkStats link_stats = link.stats();
  RecordProperty("bench_stats", *stats);
  RecordProperty("host_frames_bad", std::to_string(link_stats.frames_bad));
  RecordProperty("firmware_frames_bad", std::to_string(s.rx_bad_frames));
  RecordProperty("resends", std::to_string(link_stats.resends));
  EXPECT_GT(link_stats.frames_bad + link_stats.stale_replies, 0u);
  EXPECT_GT(link_stats.resends, 0u);
  EXPECT_GT(states, 50);
}

}  // namespace
}  // namespace smart
