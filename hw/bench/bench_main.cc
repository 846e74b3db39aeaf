// smart_hw_bench: the SMART head controller in simavr on a pseudo-terminal, for hardware-in-the-
// loop tests and for running `smart` against simulated hardware. Prints "pty PATH" first.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <exception>
#include <iostream>

#include "head_bench.h"

int main(int argc, char** argv) {
  smart::bench::BenchOptions options;
  options.firmware = SMART_FW_ELF_DEFAULT;
  CLI::App app{
      "SMART head controller (ATmega128 firmware in simavr) on a pseudo-terminal. "
      "Commands on stdin: cut, restore, ber RATE, drop RATE, status, stats, profile, quit.",
      "smart_hw_bench"};
  app.add_option("--firmware", options.firmware, "Firmware ELF")->capture_default_str();
  app.add_option("--speed", options.speed,
                 "Simulated seconds per wall second (1 = real time, 0 = as fast as possible)")
      ->capture_default_str();
  app.add_option("--bit-error-rate", options.bit_error_rate, "Bit flip probability per bit")
      ->capture_default_str();
  app.add_option("--drop-rate", options.drop_rate, "Byte loss probability")->capture_default_str();
  app.add_option("--seed", options.seed, "Seed of the link faults")->capture_default_str();
  app.add_option("--initial-tilt", options.initial_tilt,
                 "neck_tilt angle at power-up, rad (the encoders count 0 there)")
      ->capture_default_str();
  app.add_option("--duration", options.duration, "Simulated seconds to run (0 = until quit)")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    smart::bench::HeadBench bench(options);
    std::printf("pty %s\n", bench.ptyPath().c_str());
    std::fflush(stdout);
    const auto start = std::chrono::steady_clock::now();
    bench.run(0, stdout);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "smart_hw_bench: %.3f s simulated in %.3f s wall (%.2fx real time)\n",
                 bench.simulatedTime(), wall, bench.simulatedTime() / wall);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "smart_hw_bench: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
