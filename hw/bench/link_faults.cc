#include "link_faults.h"

#include <string>

#include "core/error.h"

namespace smart::bench {

void LinkFaults::setBitErrorRate(double rate) {
  require(rate >= 0 && rate <= 0.5,
          "link: bit error rate " + std::to_string(rate) + " is outside 0..0.5");
  flip_ = std::bernoulli_distribution(rate);
}

void LinkFaults::setDropRate(double rate) {
  require(rate >= 0 && rate <= 1, "link: drop rate " + std::to_string(rate) + " is outside 0..1");
  drop_ = std::bernoulli_distribution(rate);
}

std::optional<uint8_t> LinkFaults::pass(uint8_t byte) {
  counts_.bytes_in++;
  if (cut_) {
    counts_.bytes_cut++;
    return std::nullopt;
  }
  if (drop_.p() > 0 && drop_(rng_)) {
    counts_.bytes_dropped++;
    return std::nullopt;
  }
  if (flip_.p() > 0) {
    for (int bit = 0; bit < 8; ++bit) {
      if (flip_(rng_)) {
        byte ^= static_cast<uint8_t>(1u << bit);
        counts_.bits_flipped++;
      }
    }
  }
  counts_.bytes_out++;
  return byte;
}

}  // namespace smart::bench
