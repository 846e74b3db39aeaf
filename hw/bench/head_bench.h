// HeadBench: the SMART head's controller board in simulation. Runs the firmware ELF in simavr
// (ATmega128 at the clock the ELF declares), with four motor+gearbox+encoder models wired to its
// pins, the tilt sensor on its ADC, and its UART bridged to a pseudo-terminal through a faulty
// link. In: the ELF, options, commands on a stream. Out: the pty path, events on a stream.
#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <memory>
#include <string>

#include "link_faults.h"
#include "motor_model.h"

struct avr_t;
struct avr_irq_t;

namespace smart::bench {

// What the firmware's interrupts cost, measured in simavr's cycles since the last reset of the
// profile: per vector, how often it ran, the longest wait from its flag to its first
// instruction, and its longest and mean run (RETI included; the tick's includes the encoder
// interrupts nested in it). busy: the fraction of 4 us samples the CPU was not asleep.
struct VectorProfile {
  uint64_t runs = 0;
  uint64_t max_latency_cycles = 0;
  uint64_t max_cycles = 0;
  uint64_t total_cycles = 0;
  uint64_t pending_since = 0;  // private to the bench: cycle the flag rose, 0 = not pending
  uint64_t running_since = 0;
};
struct InterruptProfile {
  static constexpr int kVectors = 35;  // ATmega128: reset + 34
  std::array<VectorProfile, kVectors> vectors{};
  uint64_t samples = 0, busy_samples = 0;
  double busy() const { return samples ? static_cast<double>(busy_samples) / samples : 0; }
};

struct BenchOptions {
  std::filesystem::path firmware;  // ELF with an AVR_MCU section
  double speed = 1.0;              // simulated seconds per wall second; 0 = as fast as possible
  double bit_error_rate = 0;       // per bit, both directions
  double drop_rate = 0;            // per byte, both directions
  uint64_t seed = 1;
  double initial_tilt = 0;  // rad: neck_tilt at power-up (the encoders count 0 there)
  double duration = 0;      // simulated seconds to run; 0 = until "quit"
};

// Motor parameters of the SMART-v1.0 head as simulated, HeadJoint order.
std::array<MotorParams, 4> headMotorParams();

class HeadBench {
 public:
  // Throws SmartError when the ELF cannot be read, is not for an ATmega128, or the pty fails.
  explicit HeadBench(const BenchOptions& options);
  ~HeadBench();
  HeadBench(const HeadBench&) = delete;
  HeadBench& operator=(const HeadBench&) = delete;

  const std::string& ptyPath() const { return pty_path_; }
  double simulatedTime() const;

  // Runs until "quit" on commands, the end of a command pipe, or the duration. Commands, one a
  // line: cut | restore | ber RATE | drop RATE | status | stats | profile (since the last one) |
  // quit. Events go to `events`, one a line, each starting with t=SECONDS (simulated): "link cut",
  // "link restored", "motors active", "motors idle", "mcu reset", "status ...", "stats ...",
  // "profile ...".
  void run(int command_fd, std::FILE* events);
  // Runs `seconds` of simulated time as fast as it can, serving the pty every simulated ms
  // (for measurements driven from the same thread).
  void runFor(double seconds);

  const MotorModel& motor(int joint) const { return *motors_[joint]; }
  // The duty the firmware drives the joint's motor with (-1..1), from its PWM registers.
  double duty(int joint) const { return dutyOf(joint); }
  const InterruptProfile& profile() const { return profile_; }
  void resetProfile();
  // "profile": busy fraction and the encoder, tick and UART vectors, one line.
  void printProfile(std::FILE* events) const;

 private:
  static void onUartOutput(avr_irq_t* irq, uint32_t value, void* self);
  static void onUartXon(avr_irq_t* irq, uint32_t value, void* self);
  static void onUartXoff(avr_irq_t* irq, uint32_t value, void* self);
  static void onAdcTrigger(avr_irq_t* irq, uint32_t value, void* self);
  static uint64_t onMotorTick(avr_t* avr, uint64_t when, void* self);
  static void onVectorPending(avr_irq_t* irq, uint32_t value, void* hook);
  static void onVectorRunning(avr_irq_t* irq, uint32_t value, void* hook);
  // Runs the firmware up to the next simulated ms, then serves the pty and reports a reset of
  // the MCU and motor changes on `events` (may be null).
  void runMillisecond(std::FILE* events);

  double dutyOf(int joint) const;
  void stepMotors();
  void feedUart();
  void pollPty();
  void handleCommand(const std::string& line, std::FILE* events);
  void printStatus(std::FILE* events) const;

  BenchOptions options_;
  avr_t* avr_ = nullptr;
  avr_irq_t* uart_in_ = nullptr;
  avr_irq_t* adc0_ = nullptr;
  std::array<avr_irq_t*, 8> encoder_pins_{};  // A0 B0 A1 B1 A2 B2 A3 B3
  std::array<std::unique_ptr<MotorModel>, 4> motors_;
  std::array<int64_t, 4> last_count_{};
  bool uart_xon_ = true;
  std::deque<uint8_t> to_avr_, to_host_;
  LinkFaults uplink_, downlink_;  // host -> firmware, firmware -> host
  int pty_master_ = -1, pty_slave_ = -1;
  std::string pty_path_;
  uint64_t last_motor_tick_ = 0;
  bool motors_active_ = false;
  uint64_t motors_changed_cycle_ = 0;
  bool motors_reported_active_ = false;
  bool quit_ = false;
  InterruptProfile profile_;
  struct VectorHook {
    HeadBench* bench;
    int vector;
  };
  std::array<VectorHook, InterruptProfile::kVectors> vector_hooks_{};
};

}  // namespace smart::bench
