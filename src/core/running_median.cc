#include "core/running_median.h"

#include <algorithm>
#include <cmath>

namespace smart {
namespace {

constexpr double kLowest = 1e-4, kHighest = 1e5, kRatio = 1.001;
// Bin 0: below kLowest (reported as 0); the last: kHighest and above.
const int kBins = 2 + static_cast<int>(std::ceil(std::log(kHighest / kLowest) / std::log(kRatio)));

int binOf(double v) {
  if (!(v >= kLowest)) return 0;
  if (v >= kHighest) return kBins - 1;
  return 1 + static_cast<int>(std::log(v / kLowest) / std::log(kRatio));
}

double valueOf(int bin) {
  if (bin == 0) return 0;
  if (bin == kBins - 1) return kHighest;
  return kLowest * std::pow(kRatio, bin - 1 + 0.5);  // the bin's geometric middle
}

}  // namespace

RunningMedian::RunningMedian() : bins_(kBins, 0) {}

void RunningMedian::add(double value) {
  ++bins_[binOf(value)];
  ++count_;
}

double RunningMedian::median() const {
  if (count_ == 0) return 0;
  const uint64_t rank = count_ / 2 + 1;
  uint64_t seen = 0;
  for (int b = 0; b < kBins; ++b) {
    seen += bins_[b];
    if (seen >= rank) return valueOf(b);
  }
  return valueOf(kBins - 1);
}

void RunningMedian::clear() {
  std::fill(bins_.begin(), bins_.end(), 0u);
  count_ = 0;
}

}  // namespace smart
