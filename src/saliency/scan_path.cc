#include "saliency/scan_path.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace smart {
namespace {

// Sub-pixel peak: the centroid of the map above 3/4 of the peak value in the 5 x 5 window
// around the winning pixel. A parabola through three samples would do on a sharp peak, but
// saliency blobs often have flat tops, where the winning pixel is anywhere on the top and the
// centroid finds the top's middle.
cv::Point2d subPixelPeak(const cv::Mat& map, cv::Point peak) {
  constexpr int kHalf = 2;
  const float threshold = 0.75f * map.ptr<float>(peak.y)[peak.x];
  double sum = 0, sx = 0, sy = 0;
  for (int y = std::max(0, peak.y - kHalf); y <= std::min(map.rows - 1, peak.y + kHalf); ++y) {
    const float* row = map.ptr<float>(y);
    for (int x = std::max(0, peak.x - kHalf); x <= std::min(map.cols - 1, peak.x + kHalf); ++x) {
      const double w = row[x] - threshold;
      if (w <= 0) continue;
      sum += w;
      sx += w * x;
      sy += w * y;
    }
  }
  if (sum <= 0) return peak;
  return {sx / sum, sy / sum};
}

float bilinear(const cv::Mat& map, double x, double y) {
  x = std::clamp(x, 0.0, map.cols - 1.0);
  y = std::clamp(y, 0.0, map.rows - 1.0);
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const int x1 = std::min(x0 + 1, map.cols - 1), y1 = std::min(y0 + 1, map.rows - 1);
  const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
  const float* r0 = map.ptr<float>(y0);
  const float* r1 = map.ptr<float>(y1);
  return (1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x1]) + fy * ((1 - fx) * r1[x0] + fx * r1[x1]);
}

}  // namespace

RegionModulator::~RegionModulator() = default;

ScanPath::ScanPath(const SaliencyMaps& maps, const ScanPathParams& params,
                   RegionModulator* modulator) {
  reset(maps, params, modulator);
}

void ScanPath::reset(const SaliencyMaps& maps, const ScanPathParams& params,
                     RegionModulator* modulator) {
  require(!maps.saliency.empty() && maps.saliency.type() == CV_32FC1,
          "ScanPath: the saliency map is empty or not CV_32FC1");
  require(params.ior_radius_fraction > 0 && params.ior_radius_fraction <= 1,
          "ScanPath: ior_radius_fraction must be in (0, 1]");
  require(params.max_modulation_retries >= 0, "ScanPath: max_modulation_retries must be >= 0");
  require(params.modulation_candidates >= 0, "ScanPath: modulation_candidates must be >= 0");
  require(params.proto_object_share > 0 && params.proto_object_share <= 1,
          "ScanPath: proto_object_share must be in (0, 1]");
  maps_ = &maps;
  params_ = params;
  modulator_ = modulator;
  maps.saliency.copyTo(modified_);
  maps.saliency.copyTo(inhibited_);
  modulated_mask_.create(maps.saliency.size(), CV_8UC1);
  modulated_mask_.setTo(0);
  ior_radius_px_ =
      params.ior_radius_fraction * std::min(maps.image_size.width, maps.image_size.height);
  rank_ = 0;
}

AttendedRegion ScanPath::candidateAt(cv::Point peak) const {
  // Sub-pixel peak on the map the WTA sees: inhibited pixels (zero) must not pull the peak back
  // into an earlier region's IOR disc.
  const cv::Point2d map_px = subPixelPeak(inhibited_, peak);
  const cv::Point2d image_px = maps_->mapToImage(map_px);
  AttendedRegion region;
  region.x = image_px.x;
  region.y = image_px.y;
  region.radius = ior_radius_px_;
  region.saliency = inhibited_.ptr<float>(peak.y)[peak.x];
  const int x0 = static_cast<int>(std::floor(image_px.x - ior_radius_px_));
  const int y0 = static_cast<int>(std::floor(image_px.y - ior_radius_px_));
  const int x1 = static_cast<int>(std::ceil(image_px.x + ior_radius_px_)) + 1;
  const int y1 = static_cast<int>(std::ceil(image_px.y + ior_radius_px_)) + 1;
  region.roi =
      cv::Rect(cv::Point(x0, y0), cv::Point(x1, y1)) & cv::Rect(cv::Point(0, 0), maps_->image_size);
  return region;
}

void ScanPath::scaleDisc(cv::Mat& map, cv::Point2d center_map, double radius_map_x,
                         float factor) const {
  // The disc is round in image pixels; map pixels may be slightly non-square (odd sizes).
  const double rx = radius_map_x, ry = radius_map_x * maps_->scaleX() / maps_->scaleY();
  const int y_begin = std::max(0, static_cast<int>(std::floor(center_map.y - ry)));
  const int y_end = std::min(map.rows - 1, static_cast<int>(std::ceil(center_map.y + ry)));
  const int x_begin = std::max(0, static_cast<int>(std::floor(center_map.x - rx)));
  const int x_end = std::min(map.cols - 1, static_cast<int>(std::ceil(center_map.x + rx)));
  for (int y = y_begin; y <= y_end; ++y) {
    const double dy = (y - center_map.y) / ry;
    if (map.type() == CV_8UC1) {
      uint8_t* row = map.ptr<uint8_t>(y);
      for (int x = x_begin; x <= x_end; ++x) {
        const double dx = (x - center_map.x) / rx;
        if (dx * dx + dy * dy <= 1.0) row[x] = static_cast<uint8_t>(factor);
      }
    } else {
      float* row = map.ptr<float>(y);
      for (int x = x_begin; x <= x_end; ++x) {
        const double dx = (x - center_map.x) / rx;
        if (dx * dx + dy * dy <= 1.0) row[x] *= factor;
      }
    }
  }
}

double ScanPath::modulate(const AttendedRegion& region, double radius_map) {
  const cv::Point2d center_map = maps_->imageToMap({region.x, region.y});
  patch(region, scratch_patch_);
  const double gain = modulator_->gain(region, scratch_patch_);
  require(std::isfinite(gain) && gain >= 0, "ScanPath: modulator gain must be finite and >= 0");
  scaleDisc(modulated_mask_, center_map, radius_map, 1.0f);
  if (gain != 1.0) {
    // The "modified SM" of Fig. 12: refused regions sink, preferred ones rise.
    scaleDisc(modified_, center_map, radius_map, static_cast<float>(gain));
    scaleDisc(inhibited_, center_map, radius_map, static_cast<float>(gain));
  }
  return gain;
}

void ScanPath::modulateCandidates(double radius_map) {
  if (modulator_ == nullptr || params_.modulation_candidates == 0) return;
  inhibited_.copyTo(candidates_);
  for (int k = 0; k < params_.modulation_candidates; ++k) {
    double best = 0;
    cv::Point peak;
    cv::minMaxLoc(candidates_, nullptr, &best, nullptr, &peak);
    if (best <= params_.min_saliency) return;
    const AttendedRegion region = candidateAt(peak);
    scaleDisc(candidates_, maps_->imageToMap({region.x, region.y}), radius_map, 0.0f);
    if (modulated_mask_.ptr<uint8_t>(peak.y)[peak.x] == 0) modulate(region, radius_map);
  }
}

std::optional<AttendedRegion> ScanPath::next() {
  require(maps_ != nullptr, "ScanPath::next: no maps (construct or reset first)");
  const double radius_map = ior_radius_px_ / maps_->scaleX();
  modulateCandidates(radius_map);
  for (int attempt = 0;; ++attempt) {
    double best = 0;
    cv::Point peak;
    cv::minMaxLoc(inhibited_, nullptr, &best, nullptr, &peak);
    if (best <= params_.min_saliency) return std::nullopt;
    AttendedRegion region = candidateAt(peak);
    const cv::Point2d center_map = maps_->imageToMap({region.x, region.y});
    const bool ask = modulator_ != nullptr && attempt < params_.max_modulation_retries &&
                     modulated_mask_.ptr<uint8_t>(peak.y)[peak.x] == 0;
    if (ask && modulate(region, radius_map) != 1.0) continue;  // rescaled: choose again
    region.rank = ++rank_;
    scaleDisc(inhibited_, center_map, radius_map, 0.0f);  // inhibition of return
    if (params_.ior_shape == IorShape::ProtoObject) inhibitProtoObject(peak);
    return region;
  }
}

void ScanPath::inhibitProtoObject(cv::Point peak) {
  // Walther & Koch (2006) segment the winning feature map around the winner and inhibit that
  // shape, so that one elongated or large object is attended once, not once per IOR disc along
  // it. Here the winning map is the conspicuity map largest at the winner, for every model (the
  // ICA integration has no per-map share of the SM).
  const cv::Mat* winning = nullptr;
  float best = 0;
  for (const cv::Mat* plane : maps_->conspicuityMaps()) {
    if (plane->size() != inhibited_.size()) continue;
    const float v = plane->ptr<float>(peak.y)[peak.x];
    if (v > best) {
      best = v;
      winning = plane;
    }
  }
  if (winning == nullptr) return;
  // 4-connected flood fill from the winner over the pixels at or above the share.
  const float threshold = static_cast<float>(params_.proto_object_share) * best;
  proto_object_.create(inhibited_.size(), CV_8UC1);
  proto_object_.setTo(0);
  flood_.clear();
  flood_.push_back(peak);
  proto_object_.ptr<uint8_t>(peak.y)[peak.x] = 1;
  while (!flood_.empty()) {
    const cv::Point p = flood_.back();
    flood_.pop_back();
    inhibited_.ptr<float>(p.y)[p.x] = 0;
    const cv::Point neighbours[] = {{p.x - 1, p.y}, {p.x + 1, p.y}, {p.x, p.y - 1}, {p.x, p.y + 1}};
    for (const cv::Point q : neighbours) {
      if (q.x < 0 || q.y < 0 || q.x >= proto_object_.cols || q.y >= proto_object_.rows) continue;
      uint8_t& seen = proto_object_.ptr<uint8_t>(q.y)[q.x];
      if (seen || winning->ptr<float>(q.y)[q.x] < threshold) continue;
      seen = 1;
      flood_.push_back(q);
    }
  }
}

void ScanPath::inhibit(cv::Point2d center_image_px, double radius_image_px) {
  require(maps_ != nullptr, "ScanPath::inhibit: no maps (construct or reset first)");
  require(radius_image_px >= 0, "ScanPath::inhibit: radius must be >= 0");
  scaleDisc(inhibited_, maps_->imageToMap(center_image_px), radius_image_px / maps_->scaleX(),
            0.0f);
}

void ScanPath::keepThroughIor(const cv::Mat& map, double weight) {
  require(maps_ != nullptr, "ScanPath::keepThroughIor: no maps (construct or reset first)");
  require(map.type() == CV_32FC1 && map.size() == inhibited_.size(),
          "ScanPath::keepThroughIor: the map must be CV_32FC1 of the SM's size");
  const float w = static_cast<float>(weight);
  for (int y = 0; y < map.rows; ++y) {
    const float* m = map.ptr<float>(y);
    float* out = inhibited_.ptr<float>(y);
    for (int x = 0; x < map.cols; ++x) out[x] = std::max(out[x], w * m[x]);
  }
}

void ScanPath::patch(const AttendedRegion& region, FeaturePatch& out) const {
  require(maps_ != nullptr, "ScanPath::patch: no maps (construct or reset first)");
  // The square around the IOR disc, unclipped (border values repeat), so every patch has the
  // same scale and aspect; 32 x 32 bilinear samples at the sample centres.
  const auto planes = maps_->conspicuityMaps();
  static_assert(std::tuple_size_v<decltype(planes)> == kFeaturePatchMaps);
  const double side = 2 * region.radius;
  const double step = side / kFeaturePatchSide;
  const double x0 = region.x - region.radius, y0 = region.y - region.radius;
  for (int p = 0; p < kFeaturePatchMaps; ++p) {
    float* dst = out.features.data() + p * kFeaturePatchSide * kFeaturePatchSide;
    for (int v = 0; v < kFeaturePatchSide; ++v) {
      for (int u = 0; u < kFeaturePatchSide; ++u) {
        const cv::Point2d m =
            maps_->imageToMap({x0 + (u + 0.5) * step - 0.5, y0 + (v + 0.5) * step - 0.5});
        dst[v * kFeaturePatchSide + u] = std::clamp(bilinear(*planes[p], m.x, m.y), 0.0f, 1.0f);
      }
    }
  }
  out.color = region.roi.area() > 0 && !maps_->image.empty() ? maps_->image(region.roi) : cv::Mat();
}

std::vector<AttendedRegion> computeScanPath(const SaliencyMaps& maps, int count,
                                            const ScanPathParams& params,
                                            RegionModulator* modulator) {
  ScanPath path(maps, params, modulator);
  std::vector<AttendedRegion> regions;
  regions.reserve(static_cast<size_t>(std::max(0, count)));
  while (static_cast<int>(regions.size()) < count) {
    auto region = path.next();
    if (!region) break;
    regions.push_back(*region);
  }
  return regions;
}

}  // namespace smart
