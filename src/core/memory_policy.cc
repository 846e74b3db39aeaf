#include "core/memory_policy.h"

#include <malloc.h>

namespace smart {

void useFixedMmapThreshold() {
  constexpr int kThresholdBytes = 1 << 20;
  ::mallopt(M_MMAP_THRESHOLD, kThresholdBytes);  // setting it turns the dynamic threshold off
}

}  // namespace smart
