// smart_hw_steps: step responses of the firmware's position loop on the bench, per joint, and
// what the interrupts cost meanwhile. Prints a Markdown table (docs/HARDWARE.md quotes it).
#include <fcntl.h>
#include <sim_avr.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "core/error.h"
#include "head_bench.h"
#include "smart_board.h"
#include "smart_head_constants.h"
#include "smart_protocol.h"

namespace {

using smart::bench::HeadBench;

constexpr double kCountsPerRad = SMART_HEAD_COUNTS_PER_REV / (2 * M_PI);
constexpr const char* kJointNames[4] = {"neck_pan", "neck_tilt", "left_eye", "right_eye"};
constexpr int kPollMs = 20;  // READ_STATE period of the host, as in the closed loop
constexpr int kTolerance = 2;

struct StepCase {
  std::string name;
  std::array<int32_t, 4> target;  // counts, from the rest pose 0
  double window_s = 1.0;          // simulated time recorded
  // When first_ms > 0: `first` is sent at 0 and `target` first_ms later (a target moved while
  // the joints are under way, as the closed loop does every frame).
  std::array<int32_t, 4> first{};
  int first_ms = 0;
  // When stop_ms > 0: STOP at stop_ms and CALIBRATE to the shafts' counts 100 ms later, with
  // the joints still moving; only the interrupt line is printed (the locks of those commands).
  int stop_ms = 0;
};

int32_t degrees(double deg) {
  return static_cast<int32_t>(std::lround(deg * M_PI / 180 * kCountsPerRad));
}

// The host's end of the bench's pty: frames out, the last state reply in.
class Host {
 public:
  explicit Host(const std::string& pty) {
    fd_ = open(pty.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    smart::require(fd_ >= 0, "steps: cannot open " + pty);
    smart_parser_init(&parser_);
  }
  ~Host() { close(fd_); }
  void send(uint8_t type, const uint8_t* payload, uint8_t length) {
    uint8_t frame[SMART_MAX_FRAME];
    const size_t n = smart_encode_frame(type, seq_++, payload, length, frame);
    smart::require(write(fd_, frame, n) == static_cast<ssize_t>(n), "steps: pty write failed");
  }
  void setTargets(const std::array<int32_t, 4>& counts) {
    smart_targets t;
    std::copy(counts.begin(), counts.end(), t.counts);
    uint8_t payload[SMART_TARGETS_SIZE];
    send(SMART_MSG_SET_TARGETS, payload, smart_pack_targets(&t, payload));
  }
  void readState() { send(SMART_MSG_READ_STATE, nullptr, 0); }
  void stop() { send(SMART_MSG_STOP, nullptr, 0); }
  void calibrate(const std::array<int32_t, 4>& counts) {
    smart_targets t;
    std::copy(counts.begin(), counts.end(), t.counts);
    uint8_t payload[SMART_TARGETS_SIZE];
    send(SMART_MSG_CALIBRATE, payload, smart_pack_targets(&t, payload));
  }
  void poll() {
    uint8_t buffer[256];
    ssize_t n;
    while ((n = read(fd_, buffer, sizeof buffer)) > 0)
      for (ssize_t i = 0; i < n; ++i) smart_parser_push(&parser_, buffer[i], onFrame, this);
  }
  const smart_state& state() const { return state_; }
  int states() const { return states_; }
  int acks() const { return acks_; }

 private:
  static void onFrame(const smart_frame* f, void* self) {
    auto* host = static_cast<Host*>(self);
    if (f->type == (SMART_MSG_READ_STATE | SMART_REPLY) && smart_unpack_state(f, &host->state_))
      ++host->states_;
    smart_ack ack;
    if (f->type == (SMART_MSG_SET_TARGETS | SMART_REPLY) && smart_unpack_ack(f, &ack) &&
        ack.status == SMART_STATUS_OK)
      ++host->acks_;
  }
  int fd_ = -1;
  uint8_t seq_ = 0;
  smart_parser parser_;
  smart_state state_{};
  int states_ = 0, acks_ = 0;
};

struct JointFigures {
  double reach_ms = NAN;   // first within kTolerance counts of the target
  double settle_ms = NAN;  // within kTolerance from then to the end of the window
  double overshoot = 0;    // counts past the target, in the direction of the step
  double peak_speed = 0;   // rad/s
};

// Times from the firmware's first drive of the joint (the frame has arrived and a tick ran).
JointFigures figures(const std::vector<int64_t>& counts, const std::vector<double>& speeds,
                     const std::vector<bool>& driven, int32_t target) {
  JointFigures f;
  size_t start = 0;
  while (start < driven.size() && !driven[start]) ++start;
  if (start == driven.size()) return f;
  const double direction = target >= 0 ? 1 : -1;
  size_t last_outside = start;
  for (size_t i = start; i < counts.size(); ++i) {
    const bool inside = std::abs(counts[i] - target) <= kTolerance;
    if (inside && std::isnan(f.reach_ms)) f.reach_ms = static_cast<double>(i - start);
    if (!inside) last_outside = i;
    f.overshoot = std::max(f.overshoot, direction * static_cast<double>(counts[i] - target));
    f.peak_speed = std::max(f.peak_speed, std::abs(speeds[i]));
  }
  if (last_outside + 1 < counts.size()) f.settle_ms = static_cast<double>(last_outside + 1 - start);
  return f;
}

std::string milliseconds(double ms) {
  return std::isnan(ms) ? "never" : std::to_string(std::lround(ms));
}

void runCase(const StepCase& c, const smart::bench::BenchOptions& options, bool print_profile) {
  const double window_s = c.window_s;
  HeadBench bench(options);
  Host host(bench.ptyPath());
  bench.runFor(0.05);  // the UART's receiver is on
  host.readState();
  bench.runFor(0.02);
  host.poll();
  bench.resetProfile();
  host.setTargets(c.first_ms > 0 ? c.first : c.target);
  const int window_ms = static_cast<int>(std::lround(window_s * 1000));
  std::array<std::vector<int64_t>, 4> counts;
  std::array<std::vector<double>, 4> speeds;
  std::array<std::vector<bool>, 4> driven;
  for (int ms = 0; ms < window_ms; ++ms) {
    bench.runFor(0.001);
    host.poll();
    if (ms % kPollMs == kPollMs - 1) host.readState();
    if (c.first_ms > 0 && ms == c.first_ms) host.setTargets(c.target);
    if (c.stop_ms > 0 && ms == c.stop_ms) host.stop();
    if (c.stop_ms > 0 && ms == c.stop_ms + 100) {
      std::array<int32_t, 4> now;
      for (int j = 0; j < 4; ++j) now[j] = static_cast<int32_t>(bench.motor(j).count());
      host.calibrate(now);
    }
    for (int j = 0; j < 4; ++j) {
      counts[j].push_back(bench.motor(j).count());
      speeds[j].push_back(bench.motor(j).velocity());
      driven[j].push_back(bench.duty(j) != 0);
    }
  }
  const smart::bench::InterruptProfile profile = bench.profile();
  if (print_profile) bench.printProfile(stderr);
  // The last state reply, against the shafts of the same moment (the joints are still by now).
  host.readState();
  bench.runFor(0.03);
  host.poll();
  const smart_state& s = host.state();
  smart::require(host.acks() == (c.first_ms > 0 ? 2 : 1),
                 "steps: the firmware did not accept the targets of '" + c.name + "'");
  for (int j = 0; j < 4; ++j) {
    if (c.target[j] == 0 || c.stop_ms > 0) continue;
    const JointFigures f = figures(counts[j], speeds[j], driven[j], c.target[j]);
    std::printf("| %s | %s | %+.1f deg | %s | %s | %.0f (%.1f %%) | %.2f | %+lld |\n",
                c.name.c_str(), kJointNames[j], c.target[j] / kCountsPerRad * 180 / M_PI,
                milliseconds(f.reach_ms).c_str(), milliseconds(f.settle_ms).c_str(), f.overshoot,
                100 * f.overshoot / std::abs(c.target[j]), f.peak_speed,
                static_cast<long long>(s.position[j] - bench.motor(j).count()));
  }
  // Encoder interrupts: the longest wait for any of them, their total share of the CPU.
  uint64_t latency = 0, isr_max = 0;
  double isr_cycles = 0;
  for (int v = 1; v <= 8; ++v) {
    const auto& p = profile.vectors[v];
    latency = std::max(latency, p.max_latency_cycles);
    isr_max = std::max(isr_max, p.max_cycles);
    isr_cycles += static_cast<double>(p.total_cycles);
  }
  const auto& tick = profile.vectors[15];
  if (c.stop_ms > 0) {
    std::printf("| %s | all | | | | | |", c.name.c_str());
    for (int j = 0; j < 4; ++j)
      std::printf(" %+lld", static_cast<long long>(s.position[j] - bench.motor(j).count()));
    std::printf(" |\n");
  }
  std::printf(
      "|  | cpu busy %.1f %%, encoder isr %.1f %% (longest %llu cycles, longest wait %llu), "
      "tick mean %.0f / max %llu cycles, encoder fault %s |  |  |  |  |  |\n",
      100 * profile.busy(), 100 * isr_cycles / (window_s * SMART_BOARD_F_CPU),
      static_cast<unsigned long long>(isr_max), static_cast<unsigned long long>(latency),
      tick.runs ? static_cast<double>(tick.total_cycles) / tick.runs : 0.0,
      static_cast<unsigned long long>(tick.max_cycles),
      (s.fault_flags & SMART_FAULT_ENCODER) ? "**yes**" : "no");
  std::fflush(stdout);
}

// simavr's messages ("Loaded ... .text") go to stderr, off the table; its own logger's level
// rule (the core's log level, everything before a core exists).
void logToStderr(avr_t* avr, int level, const char* format, va_list arguments) {
  if (!avr || avr->log >= level) std::vfprintf(stderr, format, arguments);
}

}  // namespace

int main(int argc, char** argv) {
  avr_global_logger_set(logToStderr);
  smart::bench::BenchOptions options;
  options.firmware = SMART_FW_ELF_DEFAULT;
  options.speed = 0;
  CLI::App app{
      "Step responses of the firmware's position control on the simavr bench: per "
      "joint, the time to within 2 counts of the target and to stay there, overshoot, "
      "peak speed, lost counts; and the CPU share of the interrupts meanwhile. The host "
      "polls READ_STATE every 20 ms as the closed loop does.",
      "smart_hw_steps"};
  app.add_option("--firmware", options.firmware, "Firmware ELF")->capture_default_str();
  bool print_profile = false;
  app.add_flag("--profile", print_profile,
               "Also print each step's interrupt profile per vector on stderr (the bench's "
               "'profile' line)");
  CLI11_PARSE(app, argc, argv);
  const std::vector<StepCase> cases = {
      {"eye saccade", {0, 0, degrees(15), degrees(15)}},
      {"neck tilt up", {0, degrees(13), 0, 0}},
      {"neck tilt down", {0, degrees(-13), 0, 0}},
      {"neck pan", {degrees(15), 0, 0, 0}},
      {"hil targets", {4000, 2500, 5000, -5000}},
      {"all at full speed", {20000, 8000, 12000, -12000}, 3.0},
      // Moved to inside the braking distance while at full speed: passed, then approached back.
      {"eye 30 deg cut to 5 at 60 ms",
       {0, 0, degrees(5), degrees(5)},
       1.0,
       {0, 0, degrees(30), degrees(30)},
       60},
      {"neck pan 30 deg cut to 8 at 150 ms",
       {degrees(8), 0, 0, 0},
       1.0,
       {degrees(30), 0, 0, 0},
       150},
      {"STOP at full speed, CALIBRATE coasting", {20000, 8000, 12000, -12000}, 0.6, {}, 0, 300},
  };
  try {
    std::printf(
        "| step | joint | size | reach ms | settle ms | overshoot counts | peak rad/s | "
        "lost counts |\n|---|---|---|---|---|---|---|---|\n");
    for (const StepCase& c : cases) runCase(c, options, print_profile);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "smart_hw_steps: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
