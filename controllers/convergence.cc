#include "controllers/convergence.h"

#include <cmath>

namespace smart {

bool huntsAcrossZero(std::span<const double> errors_deg, int frames, double pixel_deg) {
  if (frames < 2 || static_cast<int>(errors_deg.size()) < frames) return false;
  bool below = false, above = false;
  for (const double e : errors_deg.last(static_cast<size_t>(frames))) {
    if (!(std::abs(e) < pixel_deg)) return false;
    below |= e < 0;
    above |= e > 0;
  }
  return below && above;
}

}  // namespace smart
