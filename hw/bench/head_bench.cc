#include "head_bench.h"

#include <avr_adc.h>
#include <avr_extint.h>
#include <avr_ioport.h>
#include <avr_uart.h>
#include <fcntl.h>
#include <pty.h>
#include <sim_avr.h>
#include <sim_elf.h>
#include <sim_interrupts.h>
#include <sim_io.h>
#include <sim_irq.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <thread>
#include <utility>

#include "core/error.h"
#include "smart_board.h"
#include "smart_head_constants.h"

namespace smart::bench {
namespace {

// ATmega128 data-space addresses (avr-libc iom128.h: I/O address + 0x20).
constexpr int kOcrLow[4] = {0x4A, 0x48, 0x78, 0x86};  // OCR1A, OCR1B, OCR1C, OCR3A
constexpr int kIcrLow[4] = {0x46, 0x46, 0x46, 0x80};  // ICR1 (timer 1), ICR3 (timer 3)
constexpr int kTccrB[4] = {0x4E, 0x4E, 0x4E, 0x8A};   // TCCR1B, TCCR3B: clock select bits
constexpr int kPortC = 0x35;
constexpr uint64_t kMotorTickCycles = 64;  // 4 us at 16 MHz: under one encoder count per tick

void noSleep(avr_t*, avr_cycle_count_t) {}  // time is paced in run(), not in sleeps

// simavr 1.6's ATmega128 core declares INT4..7 with AVR_EXTINT_DECLARE, which reads their sense
// bits ISCn0/ISCn1 from EICRA, i.e. from INT0..3's bits. On the chip they live in EICRB
// (data address 0x5A). Point them there, as the ATmega1280 core does.
void fixMega128ExtintSense(avr_t* avr) {
  constexpr uint16_t kEicrb = 0x5A;
  for (avr_io_t* io = avr->io_port; io; io = io->next) {
    if (std::strcmp(io->kind, "extint") != 0) continue;
    auto* extint = reinterpret_cast<avr_extint_t*>(io);
    for (int n = 4; n < 8; ++n) {
      extint->eint[n].isc[0].reg = kEicrb;
      extint->eint[n].isc[0].bit = static_cast<uint8_t>(2 * (n - 4));
      extint->eint[n].isc[1].reg = kEicrb;
      extint->eint[n].isc[1].bit = static_cast<uint8_t>(2 * (n - 4) + 1);
    }
    return;
  }
  throw SmartError("bench: simavr's atmega128 core has no extint module");
}

}  // namespace

std::array<MotorParams, 4> headMotorParams() {
  // Hard stops 0.05 rad beyond the model's joint ranges.
  // No-load speeds a third above the firmware's speed caps (control_gains.h): room to
  // accelerate, but never so fast that the interrupt-driven decoding loses counts.
  MotorParams neck_pan{1.6, 0.030, 0.03, 0.0, -1.62, 1.62};
  MotorParams neck_tilt{1.6, 0.030, 0.03, 0.05, -0.65, 0.85};
  MotorParams eye{2.4, 0.010, 0.03, 0.0, -0.835, 0.835};
  return {neck_pan, neck_tilt, eye, eye};
}

HeadBench::HeadBench(const BenchOptions& options)
    : options_(options), uplink_(options.seed), downlink_(options.seed * 7919 + 1) {
  uplink_.setBitErrorRate(options.bit_error_rate);
  downlink_.setBitErrorRate(options.bit_error_rate);
  uplink_.setDropRate(options.drop_rate);
  downlink_.setDropRate(options.drop_rate);
  require(options.speed >= 0, "bench: --speed must be >= 0");

  elf_firmware_t firmware;
  std::memset(&firmware, 0, sizeof firmware);
  const std::string elf = options.firmware.string();
  require(std::filesystem::is_regular_file(options.firmware),
          "bench: firmware " + elf + " does not exist");
  require(elf_read_firmware(elf.c_str(), &firmware) == 0,
          "bench: " + elf + " is not a readable AVR ELF");
  require(std::string(firmware.mmcu) == "atmega128",
          "bench: " + elf + " declares MCU '" + std::string(firmware.mmcu) +
              "' in its AVR_MCU section, expected atmega128");
  require(firmware.frequency == SMART_BOARD_F_CPU, "bench: " + elf + " declares " +
                                                       std::to_string(firmware.frequency) +
                                                       " Hz, expected 16000000");
  avr_ = avr_make_mcu_by_name(firmware.mmcu);
  require(avr_ != nullptr, "bench: simavr has no atmega128 core");
  avr_init(avr_);
  avr_load_firmware(avr_, &firmware);  // copies the images into the core
  std::free(firmware.flash);
  std::free(firmware.eeprom);
  std::free(firmware.fuse);
  std::free(firmware.lockbits);
  avr_->sleep = noSleep;
  avr_->log = 1;

  uint32_t flags = 0;
  avr_ioctl(avr_, AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
  flags &= ~(AVR_UART_FLAG_STDIO | AVR_UART_FLAG_POLL_SLEEP);
  avr_ioctl(avr_, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
  avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT),
                          onUartOutput, this);
  avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XON),
                          onUartXon, this);
  avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XOFF),
                          onUartXoff, this);
  uart_in_ = avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT);
  avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_OUT_TRIGGER),
                          onAdcTrigger, this);
  adc0_ = avr_io_getirq(avr_, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_ADC0);

  const char* ports = SMART_BOARD_ENCODER_PORTS;
  const int pins[8] = SMART_BOARD_ENCODER_PINS;
  for (int i = 0; i < 8; ++i) {
    encoder_pins_[i] = avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ(ports[i]), pins[i]);
    require(encoder_pins_[i] != nullptr, "bench: no IRQ for encoder pin");
  }
  const auto params = headMotorParams();
  for (int j = 0; j < 4; ++j) {
    const double initial = j == 1 ? options.initial_tilt : 0.0;
    motors_[j] = std::make_unique<MotorModel>(params[j], SMART_HEAD_COUNTS_PER_REV, initial);
    // Count 0 is channels 00, the pins' reset level: nothing to raise until the joint moves.
    last_count_[j] = motors_[j]->count();
  }
  // simavr polls a low pin every cycle while INTn is in (the reset) low-level mode: 8 pins held
  // low at count 0 made the bench 10x slower. The firmware uses edges only.
  for (uint8_t n = 0; n < 8; ++n) avr_extint_set_strict_lvl_trig(avr_, n, 0);
  fixMega128ExtintSense(avr_);
  avr_cycle_timer_register(avr_, kMotorTickCycles, onMotorTick, this);
  for (int v = 1; v < InterruptProfile::kVectors; ++v) {
    avr_irq_t* irq = avr_get_interrupt_irq(avr_, static_cast<uint8_t>(v));
    if (!irq) continue;  // a vector no peripheral of the simulated core raises
    vector_hooks_[v] = {this, v};
    avr_irq_register_notify(irq + AVR_INT_IRQ_PENDING, onVectorPending, &vector_hooks_[v]);
    avr_irq_register_notify(irq + AVR_INT_IRQ_RUNNING, onVectorRunning, &vector_hooks_[v]);
  }

  char name[256] = {};
  require(openpty(&pty_master_, &pty_slave_, name, nullptr, nullptr) == 0,
          std::string("bench: openpty failed: ") + std::strerror(errno));
  termios raw{};
  tcgetattr(pty_slave_, &raw);
  cfmakeraw(&raw);
  tcsetattr(pty_slave_, TCSANOW, &raw);
  // The bench keeps its slave end open so that the master never sees a hang-up between clients.
  fcntl(pty_master_, F_SETFL, fcntl(pty_master_, F_GETFL) | O_NONBLOCK);
  pty_path_ = name;
}

HeadBench::~HeadBench() {
  if (pty_master_ >= 0) close(pty_master_);
  if (pty_slave_ >= 0) close(pty_slave_);
  if (avr_) avr_terminate(avr_);
}

double HeadBench::simulatedTime() const {
  return static_cast<double>(avr_->cycle) / static_cast<double>(avr_->frequency);
}

void HeadBench::onUartOutput(avr_irq_t*, uint32_t value, void* self) {
  auto* bench = static_cast<HeadBench*>(self);
  if (auto byte = bench->downlink_.pass(static_cast<uint8_t>(value)))
    bench->to_host_.push_back(*byte);
}

void HeadBench::onUartXon(avr_irq_t*, uint32_t, void* self) {
  auto* bench = static_cast<HeadBench*>(self);
  bench->uart_xon_ = true;
  bench->feedUart();
}

void HeadBench::onUartXoff(avr_irq_t*, uint32_t, void* self) {
  static_cast<HeadBench*>(self)->uart_xon_ = false;
}

// The tilt sensor (smart_board.h): a still head pitched down by theta reads -g sin(theta).
void HeadBench::onAdcTrigger(avr_irq_t*, uint32_t, void* self) {
  auto* bench = static_cast<HeadBench*>(self);
  const double tilt = bench->motors_[1]->angle();
  const double mv = SMART_BOARD_TILT_ZERO_MV - SMART_BOARD_TILT_MV_PER_G * std::sin(tilt);
  avr_raise_irq(bench->adc0_, static_cast<uint32_t>(std::lround(mv)));
}

// The flag of a vector rose (1; again while pending for a masked vector) or was cleared (0).
void HeadBench::onVectorPending(avr_irq_t*, uint32_t value, void* hook) {
  const auto* h = static_cast<VectorHook*>(hook);
  VectorProfile& p = h->bench->profile_.vectors[h->vector];
  if (!value)
    p.pending_since = 0;
  else if (!p.pending_since)
    p.pending_since = h->bench->avr_->cycle;
}

// The vector was taken (1) or returned from (0, RETI).
void HeadBench::onVectorRunning(avr_irq_t*, uint32_t value, void* hook) {
  const auto* h = static_cast<VectorHook*>(hook);
  VectorProfile& p = h->bench->profile_.vectors[h->vector];
  const uint64_t now = h->bench->avr_->cycle;
  if (value) {
    if (p.pending_since)
      p.max_latency_cycles = std::max(p.max_latency_cycles, now - p.pending_since);
    p.pending_since = 0;
    p.running_since = now;
    ++p.runs;
  } else if (p.running_since) {
    const uint64_t cycles = now - p.running_since;
    p.max_cycles = std::max(p.max_cycles, cycles);
    p.total_cycles += cycles;
    p.running_since = 0;
  }
}

void HeadBench::resetProfile() {
  for (VectorProfile& p : profile_.vectors) {
    const uint64_t pending = p.pending_since, running = p.running_since;
    p = VectorProfile{};
    p.pending_since = pending ? avr_->cycle : 0;
    p.running_since = running ? avr_->cycle : 0;
  }
  profile_.samples = profile_.busy_samples = 0;
}

void HeadBench::printProfile(std::FILE* events) const {
  std::fprintf(events, "t=%.6f profile busy=%.4f", simulatedTime(), profile_.busy());
  // INT0..7 (the encoders), TIMER0_COMP (the tick), USART0 RX, UDRE.
  static constexpr std::pair<int, const char*> kShown[] = {
      {1, "INT0"},         {2, "INT1"},       {3, "INT2"},        {4, "INT3"},
      {5, "INT4"},         {6, "INT5"},       {7, "INT6"},        {8, "INT7"},
      {15, "TIMER0_COMP"}, {18, "USART0_RX"}, {19, "USART0_UDRE"}};
  for (const auto& [v, name] : kShown) {
    const VectorProfile& p = profile_.vectors[v];
    if (!p.runs) continue;
    std::fprintf(events, " %s=runs:%llu,latency_max:%llu,cycles_max:%llu,cycles_mean:%.0f", name,
                 static_cast<unsigned long long>(p.runs),
                 static_cast<unsigned long long>(p.max_latency_cycles),
                 static_cast<unsigned long long>(p.max_cycles),
                 static_cast<double>(p.total_cycles) / static_cast<double>(p.runs));
  }
  std::fprintf(events, "\n");
}

uint64_t HeadBench::onMotorTick(avr_t* avr, uint64_t when, void* self) {
  auto* bench = static_cast<HeadBench*>(self);
  bench->last_motor_tick_ = when;
  ++bench->profile_.samples;
  if (avr->state != cpu_Sleeping) ++bench->profile_.busy_samples;
  bench->stepMotors();
  return when + kMotorTickCycles;
}

// Duty from the PWM registers: OCR / (TOP + 1), signed by the direction pin; 0 while the
// timer is stopped.
double HeadBench::dutyOf(int joint) const {
  const uint8_t* d = avr_->data;
  if ((d[kTccrB[joint]] & 0x07) == 0) return 0;
  const int ocr = d[kOcrLow[joint]] | (d[kOcrLow[joint] + 1] << 8);
  const int top = d[kIcrLow[joint]] | (d[kIcrLow[joint] + 1] << 8);
  const double duty = std::min(1.0, ocr / static_cast<double>(top + 1));
  return (d[kPortC] & (1 << joint)) ? duty : -duty;
}

// Integrates the motors and drives every encoder edge the travel produced into the pins.
void HeadBench::stepMotors() {
  const double dt = static_cast<double>(kMotorTickCycles) / avr_->frequency;
  bool active = false;
  for (int j = 0; j < 4; ++j) {
    const double duty = dutyOf(j);
    active = active || duty != 0;
    motors_[j]->step(duty, dt);
    const int64_t count = motors_[j]->count();
    while (last_count_[j] != count) {
      last_count_[j] += count > last_count_[j] ? 1 : -1;
      avr_raise_irq(encoder_pins_[2 * j], MotorModel::channelA(last_count_[j]));
      avr_raise_irq(encoder_pins_[2 * j + 1], MotorModel::channelB(last_count_[j]));
    }
  }
  if (active != motors_active_) {
    motors_active_ = active;
    motors_changed_cycle_ = avr_->cycle;
  }
}

void HeadBench::feedUart() {
  while (uart_xon_ && !to_avr_.empty()) {
    const uint8_t byte = to_avr_.front();
    to_avr_.pop_front();
    avr_raise_irq(uart_in_, byte);
  }
}

void HeadBench::pollPty() {
  uint8_t buffer[256];
  for (;;) {
    const ssize_t n = read(pty_master_, buffer, sizeof buffer);
    if (n <= 0) break;
    for (ssize_t i = 0; i < n; ++i)
      if (auto byte = uplink_.pass(buffer[i])) to_avr_.push_back(*byte);
  }
  feedUart();
  while (!to_host_.empty()) {
    uint8_t out[256];
    size_t n = 0;
    while (n < sizeof out && n < to_host_.size()) out[n] = to_host_[n], ++n;
    const ssize_t written = write(pty_master_, out, n);
    if (written <= 0) break;  // the host is not reading: keep the bytes
    to_host_.erase(to_host_.begin(), to_host_.begin() + written);
  }
}

void HeadBench::printStatus(std::FILE* events) const {
  std::fprintf(events, "t=%.6f status angles=", simulatedTime());
  for (int j = 0; j < 4; ++j) std::fprintf(events, "%s%.6f", j ? "," : "", motors_[j]->angle());
  std::fprintf(events, " counts=");
  for (int j = 0; j < 4; ++j)
    std::fprintf(events, "%s%lld", j ? "," : "", static_cast<long long>(motors_[j]->count()));
  std::fprintf(events, " duty=");
  for (int j = 0; j < 4; ++j) std::fprintf(events, "%s%.4f", j ? "," : "", dutyOf(j));
  std::fprintf(events, " pc=0x%x\n", avr_->pc);
}

void HeadBench::handleCommand(const std::string& line, std::FILE* events) {
  std::istringstream in(line);
  std::string word;
  in >> word;
  const double t = simulatedTime();
  if (word == "cut" || word == "restore") {
    uplink_.setCut(word == "cut");
    downlink_.setCut(word == "cut");
    std::fprintf(events, "t=%.6f link %s\n", t, word == "cut" ? "cut" : "restored");
  } else if (word == "ber" || word == "drop") {
    double rate = 0;
    if (!(in >> rate)) {
      std::fprintf(events, "t=%.6f error '%s' needs a rate\n", t, line.c_str());
      return;
    }
    try {
      if (word == "ber")
        uplink_.setBitErrorRate(rate), downlink_.setBitErrorRate(rate);
      else
        uplink_.setDropRate(rate), downlink_.setDropRate(rate);
      std::fprintf(events, "t=%.6f %s %g\n", t, word.c_str(), rate);
    } catch (const SmartError& e) {
      std::fprintf(events, "t=%.6f error %s\n", t, e.what());
    }
  } else if (word == "status") {
    printStatus(events);
  } else if (word == "profile") {
    printProfile(events);
    resetProfile();
  } else if (word == "stats") {
    const auto& up = uplink_.counts();
    const auto& down = downlink_.counts();
    std::fprintf(events,
                 "t=%.6f stats up_bytes=%llu up_flipped_bits=%llu up_dropped=%llu up_cut=%llu "
                 "down_bytes=%llu down_flipped_bits=%llu down_dropped=%llu down_cut=%llu\n",
                 t, (unsigned long long)up.bytes_in, (unsigned long long)up.bits_flipped,
                 (unsigned long long)up.bytes_dropped, (unsigned long long)up.bytes_cut,
                 (unsigned long long)down.bytes_in, (unsigned long long)down.bits_flipped,
                 (unsigned long long)down.bytes_dropped, (unsigned long long)down.bytes_cut);
  } else if (word == "quit") {
    quit_ = true;
  } else if (!word.empty()) {
    std::fprintf(events,
                 "t=%.6f error unknown command '%s' (cut, restore, ber R, drop R, "
                 "status, stats, profile, quit)\n",
                 t, word.c_str());
  }
  std::fflush(events);
}

void HeadBench::runMillisecond(std::FILE* events) {
  const uint64_t until = avr_->cycle + avr_->frequency / 1000;
  while (avr_->cycle < until) {
    const int state = avr_run(avr_);
    if (state == cpu_Done || state == cpu_Crashed)
      throw SmartError("bench: the firmware " +
                       std::string(state == cpu_Done ? "stopped" : "crashed") +
                       " at t=" + std::to_string(simulatedTime()) + " s (pc 0x" +
                       [this] {
                         std::ostringstream s;
                         s << std::hex << avr_->pc;
                         return s.str();
                       }() +
                       ")");
  }
  // A reset of the MCU (its watchdog) clears simavr's cycle timers: re-arm the motors.
  if (avr_->cycle > last_motor_tick_ + 4 * kMotorTickCycles) {
    if (events) std::fprintf(events, "t=%.6f mcu reset\n", simulatedTime()), std::fflush(events);
    avr_cycle_timer_register(avr_, kMotorTickCycles, onMotorTick, this);
    last_motor_tick_ = avr_->cycle;
  }
  pollPty();
  if (motors_active_ != motors_reported_active_) {
    motors_reported_active_ = motors_active_;
    if (events) {
      std::fprintf(events, "t=%.6f motors %s\n",
                   static_cast<double>(motors_changed_cycle_) / avr_->frequency,
                   motors_active_ ? "active" : "idle");
      std::fflush(events);
    }
  }
}

void HeadBench::runFor(double seconds) {
  const double end = simulatedTime() + seconds;
  while (simulatedTime() < end - 1e-9) runMillisecond(nullptr);
}

void HeadBench::run(int command_fd, std::FILE* events) {
  if (command_fd >= 0) fcntl(command_fd, F_SETFL, fcntl(command_fd, F_GETFL) | O_NONBLOCK);
  const auto wall_start = std::chrono::steady_clock::now();
  const double sim_start = simulatedTime();
  std::string command_line;
  bool commands_open = command_fd >= 0;
  while (!quit_) {
    runMillisecond(events);
    while (commands_open) {
      char c;
      const ssize_t n = read(command_fd, &c, 1);
      if (n == 0) {
        // End of a pipe means whoever drives the bench is gone (a test that died): stop with
        // it rather than run on forever. Other input (/dev/null, a file) just ends.
        struct stat st {};
        if (fstat(command_fd, &st) == 0 && S_ISFIFO(st.st_mode)) quit_ = true;
        commands_open = false;
      }
      if (n <= 0) break;
      if (c == '\n') {
        handleCommand(command_line, events);
        command_line.clear();
      } else {
        command_line += c;
      }
    }
    const double simulated = simulatedTime() - sim_start;
    if (options_.duration > 0 && simulated >= options_.duration) break;
    if (options_.speed > 0) {
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      const double ahead = simulated / options_.speed - wall;
      if (ahead > 0.002) std::this_thread::sleep_for(std::chrono::duration<double>(ahead));
    }
  }
}

}  // namespace smart::bench
