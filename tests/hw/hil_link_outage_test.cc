// Hardware-in-the-loop: the closed loop through the firmware in the simavr bench while the bench
// injects link faults (bit errors at 1e-3 for 60 s, then cuts of 0.3, 1 and 5 s). The loop rides
// through each, logs each cut as an outage, never sends or executes a target beyond the limits,
// and a cut longer than the give-up time ends the run with one clear line.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "backends/backend_factory.h"
#include "bench_process.h"
#include "controllers/observer_list.h"
#include "controllers/vergence_controller.h"
#include "core/error.h"
#include "core/image_io.h"
#include "eval/run_log.h"
#include "saliency/saliency_params.h"
#include "support/run_smart.h"

namespace smart {
namespace {

using namespace std::chrono;
using test::BenchProcess;

// The head as the controller uses it, checking every target sent and every state read against
// the joint limits (the firmware's, in radians).
class LimitCheckingHead final : public HeadBackend {
 public:
  explicit LimitCheckingHead(HeadBackend& inner) : inner_(inner), limits_(inner.limits()) {}
  std::string name() const override { return inner_.name(); }
  HeadState read() override {
    const HeadState s = inner_.read();
    for (int j = 0; j < kHeadJointCount; ++j)
      if (s.angles[j] < limits_.lower[j] - 1e-3 || s.angles[j] > limits_.upper[j] + 1e-3)
        ++states_beyond;
    return s;
  }
  void write(const JointVector& targets) override {
    for (int j = 0; j < kHeadJointCount; ++j)
      if (targets[j] < limits_.lower[j] || targets[j] > limits_.upper[j]) ++targets_beyond;
    inner_.write(targets);
  }
  void grab(StereoFrame& frame) override { inner_.grab(frame); }
  void wait(double seconds) override { inner_.wait(seconds); }
  void stop() override { inner_.stop(); }
  void placeAt(const JointVector& q) override { inner_.placeAt(q); }
  JointLimits limits() const override { return limits_; }
  EncoderCalibration encoder() const override { return inner_.encoder(); }
  double baseline() const override { return inner_.baseline(); }
  std::vector<LinkOutage> takeLinkOutages() override { return inner_.takeLinkOutages(); }
  int targets_beyond = 0, states_beyond = 0;

 private:
  HeadBackend& inner_;
  JointLimits limits_;
};

// Frames and fixations, and the frames since the last restore of the link.
class Counter final : public VergenceObserver {
 public:
  void onFrame(const FrameView&) override { ++frames; }
  void onFixation(const FixationEvent&) override { ++fixations; }
  std::atomic<int> frames{0}, fixations{0};
};

BackendOptions serialThrough(const BenchProcess& bench, double give_up_s) {
  BackendOptions o;
  o.backend = "serial";
  o.port = bench.pty();
  o.cameras = "sim";
  o.scene = (projectDataDir() / "scenes" / "near_far.xml").string();
  o.link_give_up_s = give_up_s;
  return o;
}

TEST(HilLinkOutage, TheLoopRidesThroughBitErrorsAndCutsAndLogsEachOutage) {
  BenchProcess bench({"--seed", "21"});
  Backend backend = makeBackend(serialThrough(bench, 10));
  LimitCheckingHead head(*backend.head);
  VergenceController controller(head, backend.kinematics, {}, SaliencyParams{});
  const std::string log_path = test::makeTempDir("hil-outage") + "/run.jsonl";
  RunLog log(log_path, backend.truth.get());
  Counter counter;
  ObserverList observers;
  observers.add(&log);
  observers.add(&counter);

  // The faults, on the wall clock, while the loop runs on this thread.
  std::atomic<bool> done{false};
  std::vector<int> frames_at;  // counter.frames when each fault ended
  std::vector<int> fixations_at;
  std::thread faults([&] {
    const auto at = [&](double s) {
      std::this_thread::sleep_until(steady_clock::now() + duration<double>(s));
    };
    at(2);
    bench.command("ber 1e-3");
    at(60);
    bench.command("ber 0");
    frames_at.push_back(counter.frames);
    fixations_at.push_back(counter.fixations);
    for (double cut : {0.3, 1.0, 5.0}) {
      at(3);
      bench.command("cut");
      at(cut);
      bench.command("restore");
      frames_at.push_back(counter.frames);
      fixations_at.push_back(counter.fixations);
    }
    at(4);
    done = true;
  });
  while (!done) controller.step(&observers);
  faults.join();
  log.finish(controller.summary());

  std::vector<double> outages;
  std::ifstream in(log_path);
  for (std::string line; std::getline(in, line);) {
    const auto j = nlohmann::json::parse(line);
    if (j["event"] == "link_outage") outages.push_back(j["duration_s"].get<double>());
  }
  std::printf("%d frames, %d fixations; outages:", counter.frames.load(), counter.fixations.load());
  for (double d : outages) std::printf(" %.2f s", d);
  std::printf("\n");
  // Fixations during the 60 s of bit errors, and frames after every cut.
  EXPECT_GE(fixations_at[0], 2) << "the loop works through bit errors";
  for (size_t k = 1; k < frames_at.size(); ++k)
    EXPECT_GT((k + 1 < frames_at.size() ? frames_at[k + 1] : counter.frames.load()) - frames_at[k],
              20)
        << "the loop resumed after cut " << k;
  // Each cut is logged as an outage about as long as the cut (bit errors may add short ones).
  for (double cut : {0.3, 1.0, 5.0}) {
    const bool logged = std::any_of(outages.begin(), outages.end(),
                                    [&](double d) { return d >= cut - 0.1 && d <= cut + 1.0; });
    EXPECT_TRUE(logged) << "no outage logged for the " << cut << " s cut";
  }
  EXPECT_EQ(head.targets_beyond, 0);
  EXPECT_EQ(head.states_beyond, 0);
}

// A cut longer than the give-up time: `smart run` ends with one line saying the link is lost.
TEST(HilLinkOutage, ACutLongerThanTheGiveUpTimeEndsTheRunWithOneLine) {
  BenchProcess bench({"--seed", "22"});
  std::thread cut([&] {
    std::this_thread::sleep_for(seconds(4));
    bench.command("cut");
  });
  const auto start = steady_clock::now();
  const test::CommandResult r =
      test::runSmart({"run", "--backend", "serial", "--port", bench.pty(), "--cameras", "sim",
                      "--scene", (projectDataDir() / "scenes" / "near_far.xml").string(),
                      "--fixations", "1000", "--max-frames", "100000", "--link-give-up", "2"});
  cut.join();
  const double s = duration<double>(steady_clock::now() - start).count();
  EXPECT_EQ(r.exit_code, 1);
  const std::string last = r.err.substr(
      r.err.rfind("smart: error: ") == std::string::npos ? 0 : r.err.rfind("smart: error: "));
  EXPECT_NE(last.find("the link is lost, giving up"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(last.begin(), last.end(), '\n'), 1) << last;
  EXPECT_LT(s, 4 + 2 + 2) << "gave up about 2 s after the cut, and exited";
}

}  // namespace
}  // namespace smart
