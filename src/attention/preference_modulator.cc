#include "attention/preference_modulator.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace smart {

FeatureLayout saliencyFeatureLayout() {
  return {{"I-centre", "O-centre", "S-centre", "C-centre", "r", "g", "b"}, kFeaturePatchSide};
}

void preferenceInput(const AttendedRegion& region, const FeaturePatch& patch,
                     PreferenceInput& out) {
  constexpr int n = kFeaturePatchSide;
  // Conspicuity maps: the FeaturePatch samples the disc's square at n x n; its centre square of
  // kPreferenceCentreFraction of the side is resampled (nearest) to n x n.
  const double first = 0.5 * (1.0 - kPreferenceCentreFraction) * n;
  for (int p = 0; p < kFeaturePatchMaps; ++p) {
    const float* src = patch.features.data() + p * n * n;
    float* dst = out.data() + p * n * n;
    for (int v = 0; v < n; ++v) {
      const int sv =
          std::clamp(static_cast<int>(first + (v + 0.5) * kPreferenceCentreFraction), 0, n - 1);
      for (int u = 0; u < n; ++u) {
        const int su =
            std::clamp(static_cast<int>(first + (u + 0.5) * kPreferenceCentreFraction), 0, n - 1);
        dst[v * n + u] = src[sv * n + su];
      }
    }
  }
  // Chromaticity of the image pixels over the same centre square (nearest pixel per sample);
  // patch.color is the image inside region.roi.
  float* r_map = out.data() + kFeaturePatchMaps * n * n;
  float* g_map = r_map + n * n;
  float* b_map = g_map + n * n;
  const cv::Mat& color = patch.color;
  if (color.empty() || color.type() != CV_8UC3) {
    std::fill(r_map, r_map + 3 * n * n, 1.0f / 3.0f);
    return;
  }
  const double half = region.radius * kPreferenceCentreFraction;
  const double step = 2 * half / n;
  for (int v = 0; v < n; ++v) {
    const double y = region.y - half + (v + 0.5) * step - region.roi.y;
    const int row = std::clamp(static_cast<int>(std::lround(y)), 0, color.rows - 1);
    const cv::Vec3b* pixels = color.ptr<cv::Vec3b>(row);
    for (int u = 0; u < n; ++u) {
      const double x = region.x - half + (u + 0.5) * step - region.roi.x;
      const cv::Vec3b bgr = pixels[std::clamp(static_cast<int>(std::lround(x)), 0, color.cols - 1)];
      const float sum = float(bgr[0]) + float(bgr[1]) + float(bgr[2]);
      const int i = v * n + u;
      if (sum < 1.0f) {
        r_map[i] = g_map[i] = b_map[i] = 1.0f / 3.0f;
      } else {
        r_map[i] = bgr[2] / sum;
        g_map[i] = bgr[1] / sum;
        b_map[i] = bgr[0] / sum;
      }
    }
  }
}

PreferenceModulator::PreferenceModulator(const PreferenceMemory& memory)
    : memory_(memory), buffers_(memory.makeBuffers()) {
  require(memory.layout() == saliencyFeatureLayout(),
          "preference memory of feature layout " + memory.layout().describe() +
              ", the saliency stage's patches are " + saliencyFeatureLayout().describe());
}

double PreferenceModulator::gain(const AttendedRegion& region, const FeaturePatch& patch) {
  preferenceInput(region, patch, input_);
  last_ = memory_.judge(asVector(input_), buffers_);
  return memory_.gain(last_);
}

}  // namespace smart
