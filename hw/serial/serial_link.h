// SerialLink: the host end of the head's protocol (hw/protocol) over a SerialPort: one request,
// one reply matched by sequence number, with timeouts and retries. In: commands in encoder counts.
// Out: the firmware's replies (pong, ack, state); SmartError when the head stops answering.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "head/encoder.h"
#include "head/head_defaults.h"
#include "serial_port.h"
#include "smart_protocol.h"

namespace smart {

struct SerialLinkOptions {
  std::string port;  // device, e.g. /dev/ttyUSB0 or the bench's pty
  int baud = kDefaultBaud;
  // A 66-byte state frame takes 11.5 ms at 57600 baud; the ZigBee modules add latency.
  std::chrono::milliseconds reply_timeout{80};
  int retries = 3;  // resends of an unanswered request before the link counts as down
  // A link that is down is tried again every reply_timeout until it answers (an outage, kept for
  // takeOutages()), for at most this long from the first try; then SmartError.
  std::chrono::milliseconds give_up{10000};
};

// An outage: retries + 1 tries went unanswered, and a later one was answered.
struct SerialOutage {
  uint8_t request_type = 0;
  std::chrono::steady_clock::time_point began, ended;
  int tries = 0;
};

struct SerialLinkStats {
  uint64_t requests = 0, resends = 0, stale_replies = 0, outages = 0;
  uint32_t bytes_dropped = 0, frames_bad = 0;  // the host parser's counters
};

class SerialLink {
 public:
  explicit SerialLink(const SerialLinkOptions& options);

  smart_pong ping();
  smart_state readState();
  // The ack tells which joints were refused (beyond limits); nothing moves then.
  smart_ack setTargets(const CountVector& counts);
  // SET_TARGETS and READ_STATE in one exchange (MOVE): the verdict and the state sampled when
  // the targets were taken. 23 + 49 bytes on the wire instead of 23 + 9 + 7 + 66.
  smart_motion move(const CountVector& counts);
  smart_ack calibrate(const CountVector& counts_now);
  smart_ack home();
  smart_ack stop();

  SerialLinkStats stats() const;
  void setGiveUp(std::chrono::milliseconds give_up) { options_.give_up = give_up; }
  // The outages since the last call, oldest first.
  std::vector<SerialOutage> takeOutages();
  const std::string& port() const { return port_.device(); }

 private:
  // Sends the request until its reply comes; throws SmartError when none came within give_up.
  const smart_frame& request(uint8_t type, const uint8_t* payload, uint8_t length);
  smart_ack requestAck(uint8_t type, const uint8_t* payload, uint8_t length);

  SerialLinkOptions options_;
  SerialPort port_;
  smart_parser parser_{};
  smart_frame reply_{};
  uint8_t seq_ = 0;
  bool have_reply_ = false;
  SerialLinkStats stats_;
  std::vector<SerialOutage> outages_;
};

// "SET_TARGETS" etc., for messages.
const char* messageName(uint8_t type);

}  // namespace smart
