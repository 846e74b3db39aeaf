// The link protocol: CRC-16 test vector, frame encoding, payload round trips, and the streaming
// parser's resynchronisation after corrupt, partial and swallowed frames.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "smart_protocol.h"

namespace {

using Bytes = std::vector<uint8_t>;

Bytes encode(uint8_t type, uint8_t seq, const Bytes& payload) {
  Bytes out(SMART_MAX_FRAME);
  const size_t n = smart_encode_frame(type, seq, payload.data(),
                                      static_cast<uint8_t>(payload.size()), out.data());
  out.resize(n);
  return out;
}

struct Collected {
  std::vector<smart_frame> frames;
};

void collect(const smart_frame* f, void* context) {
  static_cast<Collected*>(context)->frames.push_back(*f);
}

Collected parse(smart_parser& p, const Bytes& bytes) {
  Collected c;
  for (uint8_t b : bytes) smart_parser_push(&p, b, collect, &c);
  return c;
}

Bytes targetsPayload(int32_t a, int32_t b, int32_t c, int32_t d) {
  smart_targets t{{a, b, c, d}};
  Bytes p(SMART_TARGETS_SIZE);
  EXPECT_EQ(smart_pack_targets(&t, p.data()), SMART_TARGETS_SIZE);
  return p;
}

TEST(Crc16, CcittFalseCheckValue) {
  const char* check = "123456789";
  EXPECT_EQ(smart_crc16(reinterpret_cast<const uint8_t*>(check), 9), 0x29B1);
  EXPECT_EQ(smart_crc16(nullptr, 0), 0xFFFF);
}

TEST(Crc16, IncrementalEqualsWhole) {
  const uint8_t data[] = {1, 2, 3, 4, 5, 6, 7};
  EXPECT_EQ(smart_crc16_update(smart_crc16(data, 3), data + 3, 4), smart_crc16(data, 7));
}

TEST(Frame, LayoutIsStartLengthTypeSeqPayloadCrcLittleEndian) {
  const Bytes f = encode(SMART_MSG_PING, 7, {});
  ASSERT_EQ(f.size(), 7u);
  EXPECT_EQ(f[0], 0xA5);
  EXPECT_EQ(f[1], 0x5A);
  EXPECT_EQ(f[2], 0);
  EXPECT_EQ(f[3], SMART_MSG_PING);
  EXPECT_EQ(f[4], 7);
  const uint16_t crc = smart_crc16(f.data() + 2, 3);
  EXPECT_EQ(f[5], crc & 0xFF);
  EXPECT_EQ(f[6], crc >> 8);
}

TEST(Frame, RefusesOversizedPayload) {
  uint8_t payload[SMART_MAX_PAYLOAD + 1] = {};
  uint8_t out[SMART_MAX_FRAME + 1];
  EXPECT_EQ(smart_encode_frame(1, 0, payload, SMART_MAX_PAYLOAD + 1, out), 0u);
}

TEST(Payload, StateRoundTripsEveryField) {
  smart_state s{};
  s.status = 0;
  s.uptime_ms = 0x01020304;
  for (int j = 0; j < 4; ++j) {
    s.position[j] = -100000 * (j + 1);
    s.velocity[j] = 12345 * (j - 2);
    s.target[j] = 25000 - j;
  }
  s.fault_flags = SMART_FAULT_WATCHDOG | SMART_FAULT_STOPPED;
  s.tilt_adc = 1023;
  s.rx_bad_frames = 65535;
  smart_frame f{};
  f.type = SMART_MSG_READ_STATE | SMART_REPLY;
  f.length = smart_pack_state(&s, f.payload);
  ASSERT_EQ(f.length, SMART_STATE_SIZE);
  smart_state back{};
  ASSERT_TRUE(smart_unpack_state(&f, &back));
  EXPECT_EQ(0, std::memcmp(&s.position, &back.position, sizeof s.position));
  EXPECT_EQ(0, std::memcmp(&s.velocity, &back.velocity, sizeof s.velocity));
  EXPECT_EQ(0, std::memcmp(&s.target, &back.target, sizeof s.target));
  EXPECT_EQ(back.uptime_ms, s.uptime_ms);
  EXPECT_EQ(back.fault_flags, s.fault_flags);
  EXPECT_EQ(back.tilt_adc, 1023);
  EXPECT_EQ(back.rx_bad_frames, 65535);
}

TEST(Payload, MotionRoundTripsEveryField) {
  smart_motion m{};
  m.status = SMART_STATUS_BEYOND_LIMIT;
  m.rejected_mask = 0x05;
  m.uptime_ms = 0xFEDCBA98u;
  for (int j = 0; j < 4; ++j) {
    m.position[j] = -25000 + 7 * j;
    m.velocity[j] = -127323 * (j - 1);
  }
  m.fault_flags = SMART_FAULT_AT_LIMIT;
  m.tilt_adc = 512;
  smart_frame f{};
  f.type = SMART_MSG_MOVE | SMART_REPLY;
  f.length = smart_pack_motion(&m, f.payload);
  ASSERT_EQ(f.length, SMART_MOTION_SIZE);
  smart_motion back{};
  ASSERT_TRUE(smart_unpack_motion(&f, &back));
  EXPECT_EQ(back.status, m.status);
  EXPECT_EQ(back.rejected_mask, 0x05);
  EXPECT_EQ(back.uptime_ms, m.uptime_ms);
  EXPECT_EQ(0, std::memcmp(&m.position, &back.position, sizeof m.position));
  EXPECT_EQ(0, std::memcmp(&m.velocity, &back.velocity, sizeof m.velocity));
  EXPECT_EQ(back.fault_flags, m.fault_flags);
  EXPECT_EQ(back.tilt_adc, 512);
  // A READ_STATE reply is not a MOVE reply, nor one byte short.
  f.type = SMART_MSG_READ_STATE | SMART_REPLY;
  EXPECT_FALSE(smart_unpack_motion(&f, &back));
  f.type = SMART_MSG_MOVE | SMART_REPLY;
  f.length = SMART_MOTION_SIZE - 1;
  EXPECT_FALSE(smart_unpack_motion(&f, &back));
  // MOVE requests carry targets like SET_TARGETS.
  smart_frame t{};
  t.type = SMART_MSG_MOVE;
  const smart_targets sent{{1, -2, 3, -4}};
  t.length = smart_pack_targets(&sent, t.payload);
  smart_targets got{};
  ASSERT_TRUE(smart_unpack_targets(&t, &got));
  EXPECT_EQ(got.counts[3], -4);
}

TEST(Payload, PongAndTargetsRoundTrip) {
  const smart_pong pong{0, 1, 0x0100, 4, 100000, 57600};
  smart_frame f{};
  f.type = SMART_MSG_PING | SMART_REPLY;
  f.length = smart_pack_pong(&pong, f.payload);
  smart_pong back{};
  ASSERT_TRUE(smart_unpack_pong(&f, &back));
  EXPECT_EQ(back.counts_per_rev, 100000u);
  EXPECT_EQ(back.baud, 57600u);
  EXPECT_EQ(back.firmware_version, 0x0100);

  smart_frame t{};
  t.type = SMART_MSG_SET_TARGETS;
  const Bytes p = targetsPayload(-25000, 12732, -1, 0x7FFFFFFF);
  t.length = static_cast<uint8_t>(p.size());
  std::memcpy(t.payload, p.data(), p.size());
  smart_targets tb{};
  ASSERT_TRUE(smart_unpack_targets(&t, &tb));
  EXPECT_EQ(tb.counts[0], -25000);
  EXPECT_EQ(tb.counts[1], 12732);
  EXPECT_EQ(tb.counts[2], -1);
  EXPECT_EQ(tb.counts[3], 0x7FFFFFFF);
}

TEST(Payload, UnpackRefusesWrongTypeOrLength) {
  smart_frame f{};
  f.type = SMART_MSG_SET_TARGETS;
  f.length = SMART_TARGETS_SIZE - 1;
  smart_targets t{};
  EXPECT_FALSE(smart_unpack_targets(&f, &t));
  f.type = SMART_MSG_READ_STATE | SMART_REPLY;
  f.length = SMART_STATE_SIZE;
  EXPECT_FALSE(smart_unpack_targets(&f, &t));
  smart_state s{};
  f.length = SMART_STATE_SIZE - 1;
  EXPECT_FALSE(smart_unpack_state(&f, &s));
}

TEST(Parser, ParsesBackToBackFrames) {
  smart_parser p;
  smart_parser_init(&p);
  Bytes stream = encode(SMART_MSG_PING, 1, {});
  const Bytes second = encode(SMART_MSG_SET_TARGETS, 2, targetsPayload(1, 2, 3, 4));
  stream.insert(stream.end(), second.begin(), second.end());
  const Collected c = parse(p, stream);
  ASSERT_EQ(c.frames.size(), 2u);
  EXPECT_EQ(c.frames[0].seq, 1);
  EXPECT_EQ(c.frames[1].type, SMART_MSG_SET_TARGETS);
  EXPECT_EQ(c.frames[1].length, SMART_TARGETS_SIZE);
  EXPECT_EQ(p.frames_ok, 2u);
  EXPECT_EQ(p.bytes_dropped, 0u);
  EXPECT_EQ(smart_parser_pending(&p), 0);
}

TEST(Parser, DropsAFrameWithAFlippedBitAndKeepsTheNext) {
  for (size_t bit = 0; bit < 8 * 23; ++bit) {  // every bit of a 23-byte SET_TARGETS frame
    smart_parser p;
    smart_parser_init(&p);
    Bytes bad = encode(SMART_MSG_SET_TARGETS, 3, targetsPayload(100, 200, 300, 400));
    ASSERT_EQ(bad.size(), 23u);
    bad[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
    const Bytes good = encode(SMART_MSG_PING, 4, {});
    Bytes stream = bad;
    stream.insert(stream.end(), good.begin(), good.end());
    // A corrupted length waits for up to a longest frame's bytes: the line goes on (idle zeros).
    stream.insert(stream.end(), SMART_MAX_FRAME, 0x00);
    const Collected c = parse(p, stream);
    ASSERT_GE(c.frames.size(), 1u) << "bit " << bit;
    EXPECT_EQ(c.frames.back().seq, 4) << "bit " << bit;
    for (const smart_frame& f : c.frames)
      EXPECT_NE(f.seq, 3) << "corrupt frame accepted, bit " << bit;
    EXPECT_EQ(p.bytes_in, p.bytes_framed + p.bytes_dropped + smart_parser_pending(&p));
  }
}

TEST(Parser, ACorruptLengthDoesNotSwallowTheFramesAfterIt) {
  smart_parser p;
  smart_parser_init(&p);
  Bytes stream = encode(SMART_MSG_PING, 1, {});
  stream[2] = SMART_MAX_PAYLOAD;  // claims 64 payload bytes: waits for 71 bytes in all
  for (uint8_t seq = 2; seq < 8; ++seq) {
    const Bytes f = encode(SMART_MSG_READ_STATE, seq, {});
    stream.insert(stream.end(), f.begin(), f.end());
  }
  Bytes tail(80, 0x00);  // idle line completes the bogus candidate's length
  stream.insert(stream.end(), tail.begin(), tail.end());
  const Collected c = parse(p, stream);
  ASSERT_EQ(c.frames.size(), 6u);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(c.frames[i].seq, i + 2);
  EXPECT_EQ(p.frames_bad, 1u);
}

TEST(Parser, APartialFrameThenAFullOne) {
  smart_parser p;
  smart_parser_init(&p);
  Bytes stream = encode(SMART_MSG_SET_TARGETS, 9, targetsPayload(5, 6, 7, 8));
  stream.resize(10);  // cut in the middle of the payload
  const Bytes f = encode(SMART_MSG_STOP, 10, {});
  stream.insert(stream.end(), f.begin(), f.end());
  stream.insert(stream.end(), 30, 0x00);
  const Collected c = parse(p, stream);
  ASSERT_EQ(c.frames.size(), 1u);
  EXPECT_EQ(c.frames[0].type, SMART_MSG_STOP);
  EXPECT_EQ(c.frames[0].seq, 10);
}

TEST(Parser, FindsFramesInRandomNoise) {
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> byte(0, 255);
  smart_parser p;
  smart_parser_init(&p);
  Bytes stream;
  for (uint8_t seq = 0; seq < 50; ++seq) {
    for (int i = 0; i < 20; ++i) stream.push_back(static_cast<uint8_t>(byte(rng)));
    const Bytes f = encode(SMART_MSG_SET_TARGETS, seq, targetsPayload(seq, -seq, 2 * seq, 0));
    stream.insert(stream.end(), f.begin(), f.end());
  }
  stream.insert(stream.end(), 80, 0x00);
  const Collected c = parse(p, stream);
  std::vector<int> seqs;
  for (const smart_frame& f : c.frames)
    if (f.type == SMART_MSG_SET_TARGETS && f.length == SMART_TARGETS_SIZE) seqs.push_back(f.seq);
  ASSERT_EQ(seqs.size(), 50u);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(seqs[i], i);
  EXPECT_GT(p.bytes_dropped, 900u);
  EXPECT_EQ(p.bytes_in, p.bytes_framed + p.bytes_dropped + smart_parser_pending(&p));
}

}  // namespace
