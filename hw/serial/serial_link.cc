#include "serial_link.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <array>

#include "core/error.h"

namespace smart {
namespace {

struct Expect {
  uint8_t type, seq;
  smart_frame* out;
  bool* found;
  uint64_t* stale;
};

void onFrame(const smart_frame* frame, void* context) {
  auto* e = static_cast<Expect*>(context);
  if (frame->type == (e->type | SMART_REPLY) && frame->seq == e->seq) {
    *e->out = *frame;
    *e->found = true;
  } else {
    ++*e->stale;  // a late reply to an earlier try, or a frame of no request of ours
  }
}

smart_targets targetsOf(const CountVector& counts) {
  smart_targets t;
  for (int j = 0; j < 4; ++j) t.counts[j] = counts[j];
  return t;
}

}  // namespace

const char* messageName(uint8_t type) {
  switch (type & ~SMART_REPLY) {
    case SMART_MSG_PING:
      return "PING";
    case SMART_MSG_SET_TARGETS:
      return "SET_TARGETS";
    case SMART_MSG_READ_STATE:
      return "READ_STATE";
    case SMART_MSG_HOME:
      return "HOME";
    case SMART_MSG_CALIBRATE:
      return "CALIBRATE";
    case SMART_MSG_STOP:
      return "STOP";
    case SMART_MSG_MOVE:
      return "MOVE";
    default:
      return "UNKNOWN";
  }
}

SerialLink::SerialLink(const SerialLinkOptions& options)
    : options_(options), port_(options.port, options.baud) {
  require(options.retries >= 0, "serial: retries must be >= 0");
  require(options.reply_timeout.count() > 0, "serial: reply timeout must be positive");
  require(options.give_up.count() >= 0, "serial: give-up time must be >= 0");
  smart_parser_init(&parser_);
}

const smart_frame& SerialLink::request(uint8_t type, const uint8_t* payload, uint8_t length) {
  std::array<uint8_t, SMART_MAX_FRAME> frame{};
  seq_ = static_cast<uint8_t>(seq_ + 1);
  const size_t size = smart_encode_frame(type, seq_, payload, length, frame.data());
  stats_.requests++;
  have_reply_ = false;
  Expect expect{type, seq_, &reply_, &have_reply_, &stats_.stale_replies};
  std::array<uint8_t, 256> buffer{};
  using Clock = std::chrono::steady_clock;
  const Clock::time_point first_try = Clock::now();
  bool down = false;
  // The same frame, same sequence number, until it is answered: every request is idempotent
  // (absolute targets), so a late reply to an earlier try is as good as the last one's.
  for (int attempt = 0;; ++attempt) {
    if (attempt > 0) stats_.resends++;
    port_.write(frame.data(), size);
    const auto deadline = Clock::now() + options_.reply_timeout;
    while (!have_reply_) {
      const auto left =
          std::chrono::duration_cast<std::chrono::microseconds>(deadline - Clock::now());
      if (left.count() <= 0) break;
      const size_t n = port_.read(buffer.data(), buffer.size(), left);
      for (size_t i = 0; i < n; ++i) smart_parser_push(&parser_, buffer[i], onFrame, &expect);
    }
    if (have_reply_) {
      if (down) {
        outages_.push_back({type, first_try, Clock::now(), attempt + 1});
        stats_.outages++;
        spdlog::warn("serial: {} on {} answered again after {:.2f} s ({} tries)", messageName(type),
                     port_.device(),
                     std::chrono::duration<double>(Clock::now() - first_try).count(), attempt + 1);
      }
      return reply_;
    }
    if (attempt == options_.retries) {
      down = true;
      spdlog::warn(
          "serial: no reply to {} from {} after {} tries: link down, trying again for "
          "up to {:.1f} s (the firmware idles the motors 250 ms after its last frame)",
          messageName(type), port_.device(), attempt + 1, options_.give_up.count() / 1000.0);
    }
    if (attempt >= options_.retries && Clock::now() - first_try >= options_.give_up)
      throw SmartError(fmt::format(
          "serial: no reply to {} from {} for {:.1f} s ({} tries of {} ms): the link is lost, "
          "giving up (the firmware has idled the motors)",
          messageName(type), port_.device(),
          std::chrono::duration<double>(Clock::now() - first_try).count(), attempt + 1,
          options_.reply_timeout.count()));
  }
}

std::vector<SerialOutage> SerialLink::takeOutages() {
  std::vector<SerialOutage> out;
  out.swap(outages_);
  return out;
}

smart_pong SerialLink::ping() {
  const smart_frame& f = request(SMART_MSG_PING, nullptr, 0);
  smart_pong pong{};
  require(smart_unpack_pong(&f, &pong), "serial: PING reply from " + port_.device() + " has " +
                                            std::to_string(f.length) + " payload bytes, expected " +
                                            std::to_string(SMART_PONG_SIZE));
  return pong;
}

smart_state SerialLink::readState() {
  const smart_frame& f = request(SMART_MSG_READ_STATE, nullptr, 0);
  smart_state state{};
  require(smart_unpack_state(&f, &state),
          "serial: READ_STATE reply from " + port_.device() + " has " + std::to_string(f.length) +
              " payload bytes, expected " + std::to_string(SMART_STATE_SIZE));
  return state;
}

smart_ack SerialLink::requestAck(uint8_t type, const uint8_t* payload, uint8_t length) {
  const smart_frame& f = request(type, payload, length);
  smart_ack ack{};
  require(smart_unpack_ack(&f, &ack), std::string("serial: ") + messageName(type) + " reply from " +
                                          port_.device() + " is malformed");
  return ack;
}

smart_ack SerialLink::setTargets(const CountVector& counts) {
  const smart_targets t = targetsOf(counts);
  uint8_t payload[SMART_TARGETS_SIZE];
  return requestAck(SMART_MSG_SET_TARGETS, payload, smart_pack_targets(&t, payload));
}

smart_motion SerialLink::move(const CountVector& counts) {
  const smart_targets t = targetsOf(counts);
  uint8_t payload[SMART_TARGETS_SIZE];
  const smart_frame& f = request(SMART_MSG_MOVE, payload, smart_pack_targets(&t, payload));
  smart_motion motion{};
  require(smart_unpack_motion(&f, &motion),
          "serial: MOVE reply from " + port_.device() + " has " + std::to_string(f.length) +
              " payload bytes, expected " + std::to_string(SMART_MOTION_SIZE));
  return motion;
}

smart_ack SerialLink::calibrate(const CountVector& counts_now) {
  const smart_targets t = targetsOf(counts_now);
  uint8_t payload[SMART_TARGETS_SIZE];
  return requestAck(SMART_MSG_CALIBRATE, payload, smart_pack_targets(&t, payload));
}

smart_ack SerialLink::home() { return requestAck(SMART_MSG_HOME, nullptr, 0); }
smart_ack SerialLink::stop() { return requestAck(SMART_MSG_STOP, nullptr, 0); }

SerialLinkStats SerialLink::stats() const {
  SerialLinkStats s = stats_;
  s.bytes_dropped = parser_.bytes_dropped;
  s.frames_bad = parser_.frames_bad;
  return s;
}

}  // namespace smart
