// Convergence tests of the vergence loop that go beyond "the error is small": an eye that hunts
// across its landmark by whole pixels (the renderer has no anti-aliasing) is on it.
#pragma once

#include <span>

namespace smart {

// True when the last `frames` errors (degrees, newest last) are all smaller than one pixel
// (`pixel_deg`) and lie on both sides of zero: the eye has been on either side of its landmark
// within the image's resolution, and the measured position cannot tell it closer.
bool huntsAcrossZero(std::span<const double> errors_deg, int frames, double pixel_deg);

}  // namespace smart
