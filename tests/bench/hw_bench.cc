// The link protocol's host-side cost: CRC-16, frame encoding and the streaming parser on clean
// and noisy streams (bytes per second; the link itself carries 5760 bytes/s at 57600 baud).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "smart_protocol.h"

namespace {

std::vector<uint8_t> stateStream(int frames, double noise_fraction, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> byte(0, 255);
  std::bernoulli_distribution noisy(noise_fraction);
  smart_state s{};
  for (int j = 0; j < 4; ++j) s.position[j] = s.target[j] = 1000 * j;
  uint8_t payload[SMART_MAX_PAYLOAD], frame[SMART_MAX_FRAME];
  std::vector<uint8_t> out;
  for (int i = 0; i < frames; ++i) {
    s.uptime_ms = static_cast<uint32_t>(i);
    const uint8_t n = smart_pack_state(&s, payload);
    const size_t size = smart_encode_frame(SMART_MSG_READ_STATE | SMART_REPLY,
                                           static_cast<uint8_t>(i), payload, n, frame);
    for (size_t k = 0; k < size; ++k)
      out.push_back(noisy(rng) ? static_cast<uint8_t>(byte(rng)) : frame[k]);
  }
  return out;
}

void countFrame(const smart_frame*, void* context) { ++*static_cast<int*>(context); }

void BM_Crc16StateFrame(benchmark::State& state) {
  std::vector<uint8_t> data(SMART_STATE_SIZE + 3, 0x5A);
  for (auto _ : state) benchmark::DoNotOptimize(smart_crc16(data.data(), data.size()));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * data.size()));
}
BENCHMARK(BM_Crc16StateFrame);

void BM_EncodeSetTargets(benchmark::State& state) {
  const smart_targets t{{4000, -2500, 5000, -5000}};
  uint8_t payload[SMART_TARGETS_SIZE], frame[SMART_MAX_FRAME];
  for (auto _ : state) {
    const uint8_t n = smart_pack_targets(&t, payload);
    benchmark::DoNotOptimize(smart_encode_frame(SMART_MSG_SET_TARGETS, 1, payload, n, frame));
  }
}
BENCHMARK(BM_EncodeSetTargets);

// Arg: share of bytes replaced by noise, per mille.
void BM_ParseStateStream(benchmark::State& state) {
  const std::vector<uint8_t> stream = stateStream(1000, state.range(0) / 1000.0, 3);
  smart_parser parser;
  int frames = 0;
  for (auto _ : state) {
    smart_parser_init(&parser);
    for (uint8_t b : stream) smart_parser_push(&parser, b, countFrame, &frames);
  }
  benchmark::DoNotOptimize(frames);
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * stream.size()));
  state.counters["frames_ok_per_1000"] = parser.frames_ok;
}
BENCHMARK(BM_ParseStateStream)->Arg(0)->Arg(1)->Arg(10);

}  // namespace
