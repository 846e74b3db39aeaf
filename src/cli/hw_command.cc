// `smart hw ping --port DEV`: shows that the link to the head's firmware works: version,
// round-trip time, joint state and the link's error counters.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "head/head_defaults.h"
#include "serial_link.h"

namespace smart::cli {
namespace {

void runPing(const SerialLinkOptions& options, int count) {
  SerialLink link(options);
  double worst_ms = 0, total_ms = 0;
  smart_pong pong{};
  for (int i = 0; i < count; ++i) {
    const auto start = std::chrono::steady_clock::now();
    pong = link.ping();
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    worst_ms = std::max(worst_ms, ms);
    total_ms += ms;
  }
  const smart_state s = link.readState();
  const SerialLinkStats st = link.stats();
  std::printf("%s: firmware %u.%u, protocol %u, %u joints, %u counts/rev, %u baud\n",
              link.port().c_str(), pong.firmware_version >> 8, pong.firmware_version & 0xFF,
              pong.protocol_version, pong.joints, pong.counts_per_rev, pong.baud);
  std::printf("ping x%d: mean %.1f ms, worst %.1f ms round trip\n", count, total_ms / count,
              worst_ms);
  std::printf("uptime %.3f s, positions %d %d %d %d counts, faults 0x%04x, tilt adc %u\n",
              s.uptime_ms / 1000.0, s.position[0], s.position[1], s.position[2], s.position[3],
              s.fault_flags, s.tilt_adc);
  std::printf("link: %llu requests, %llu resends, %u bytes dropped, %u bad frames (firmware: %u)\n",
              static_cast<unsigned long long>(st.requests),
              static_cast<unsigned long long>(st.resends), st.bytes_dropped, st.frames_bad,
              s.rx_bad_frames);
}

}  // namespace

void registerHwCommand(CLI::App& app) {
  auto* hw = app.add_subcommand("hw", "The real head's serial link (ATmega128 firmware)");
  hw->require_subcommand(1);
  auto* ping = hw->add_subcommand("ping", "Ping the firmware and print its version and state");
  auto options = std::make_shared<SerialLinkOptions>();
  auto count = std::make_shared<int>(5);
  ping->add_option("--port", options->port, "Serial device (or the bench's pty)")->required();
  ping->add_option("--baud", options->baud, "Baud rate")->default_val(kDefaultBaud);
  ping->add_option("--count", *count, "Pings to send")->default_val(5)->check(CLI::Range(1, 10000));
  ping->callback([options, count] { runPing(*options, *count); });
}

}  // namespace smart::cli
