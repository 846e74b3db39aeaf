// The SMART-v1.0 head's nominal values, written once: the image size its cameras deliver, the
// distance between its eyes and its serial link's speed. Every default elsewhere refers here.
#pragma once

namespace smart {

inline constexpr int kDefaultImageWidth = 320;
inline constexpr int kDefaultImageHeight = 240;
inline constexpr double kDefaultBaselineM = 0.12;  // metres between the optical centres
inline constexpr int kDefaultBaud = 57600;

}  // namespace smart
