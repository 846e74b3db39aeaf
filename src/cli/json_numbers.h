// Numbers in the JSON that subcommands print: rounded to a fixed step, so that the output is
// short and the same on every run (pixel positions to 1/100, saliency to 1e-5, ...).
#pragma once

#include <cmath>

namespace smart::cli {

// value rounded to the nearest 1/per.
inline double rounded(double value, double per) { return std::round(value * per) / per; }

}  // namespace smart::cli
