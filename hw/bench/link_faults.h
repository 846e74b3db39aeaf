// Fault injection on one direction of the radio link: bit flips at a rate, dropped bytes, a cut.
// In: bytes as sent. Out: the byte as received (maybe corrupted), or nothing; counts of each.
#pragma once

#include <cstdint>
#include <optional>
#include <random>

namespace smart::bench {

struct LinkFaultCounts {
  uint64_t bytes_in = 0, bytes_out = 0, bits_flipped = 0, bytes_dropped = 0, bytes_cut = 0;
};

class LinkFaults {
 public:
  explicit LinkFaults(uint64_t seed) : rng_(seed) {}

  // Probability that each bit is inverted (0..0.5); probability that a byte is lost (0..1).
  void setBitErrorRate(double rate);
  void setDropRate(double rate);
  // A cut link delivers nothing until restored.
  void setCut(bool cut) { cut_ = cut; }
  bool cut() const { return cut_; }

  std::optional<uint8_t> pass(uint8_t byte);
  const LinkFaultCounts& counts() const { return counts_; }

 private:
  std::mt19937_64 rng_;
  std::bernoulli_distribution flip_{0.0}, drop_{0.0};
  bool cut_ = false;
  LinkFaultCounts counts_;
};

}  // namespace smart::bench
