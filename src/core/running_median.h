// RunningMedian: the median of a stream of non-negative values (per-frame stage times) in fixed
// memory, from a histogram of log-spaced bins: 0.1 % relative resolution from 1e-4 to 1e5.
#pragma once

#include <cstdint>
#include <vector>

namespace smart {

class RunningMedian {
 public:
  RunningMedian();
  void add(double value);  // negative or NaN counts as 0
  // The middle value (the (n/2+1)-th smallest, as nth_element at n/2 gives), to the bin's
  // resolution; 0 when empty.
  double median() const;
  uint64_t count() const { return count_; }
  void clear();

 private:
  std::vector<uint32_t> bins_;  // sized once: no allocation per value
  uint64_t count_ = 0;
};

}  // namespace smart
