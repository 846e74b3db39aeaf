// ScanPath: winner-take-all on the saliency map with inhibition of return (IOR), one attended
// region at a time, with an optional top-down gain per candidate (the modified SM of Fig. 12).
// Input: SaliencyMaps; output: AttendedRegion, its FeaturePatch and the modified SM.
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "saliency/saliency_maps.h"
#include "saliency/saliency_params.h"

namespace smart {

struct AttendedRegion {
  int rank = 0;         // 1 = first attended (most salient)
  double x = 0, y = 0;  // sub-pixel SM peak in input-image pixels (pixel centres at integers)
  double radius = 0;    // IOR radius in input-image pixels
  double saliency = 0;  // modified SM value at the peak (= bottom-up SM without modulator)
  cv::Rect roi;         // bounding box of the IOR disc in image pixels, clipped to the image
};

// What later stages compare about a region. features: kFeaturePatchSide^2 values per map, maps
// in the order I, O, S, C, each row-major; the conspicuity map inside roi resampled (bilinear)
// to 32 x 32. Values are the maps' own [0, 1] values (not re-normalised per patch), so patches
// of different regions and images compare. color: the input pixels inside roi (a header sharing
// SaliencyMaps::image, BGR or grey as given; no copy).
inline constexpr int kFeaturePatchSide = 32;
inline constexpr int kFeaturePatchMaps = 4;
inline constexpr int kFeaturePatchSize = kFeaturePatchMaps * kFeaturePatchSide * kFeaturePatchSide;

struct FeaturePatch {
  std::array<float, kFeaturePatchSize> features{};
  cv::Mat color;
  // One map's 32 x 32 plane (0 = I, 1 = O, 2 = S, 3 = C) as a header over features.
  cv::Mat plane(int map) {
    return cv::Mat(kFeaturePatchSide, kFeaturePatchSide, CV_32FC1,
                   features.data() + map * kFeaturePatchSide * kFeaturePatchSide);
  }
};

// The top-down hook (fuzzy ART memory): gain 1 = leave the region, < 1 = refuse (sinks),
// > 1 = prefer (rises). Called once per candidate region at each winner-take-all step.
class RegionModulator {
 public:
  virtual ~RegionModulator();
  virtual double gain(const AttendedRegion& region, const FeaturePatch& patch) = 0;
};

class ScanPath {
 public:
  ScanPath() = default;
  // Starts a scan path over maps (kept by reference: maps must outlive the scan path and not
  // change until reset). modulator may be null; it is not owned.
  ScanPath(const SaliencyMaps& maps, const ScanPathParams& params,
           RegionModulator* modulator = nullptr);
  // Same, reusing this object's buffers (no allocation after the first frame of a size).
  void reset(const SaliencyMaps& maps, const ScanPathParams& params,
             RegionModulator* modulator = nullptr);

  // The next attended region (winner-take-all, then IOR of its disc and, with
  // IorShape::ProtoObject, of its proto-object), or nullopt when nothing
  // above params.min_saliency is left. With a modulator: the gains of the
  // params.modulation_candidates strongest candidates are asked first and rescale the modified
  // SM inside their discs; then the winner's gain is asked; a gain != 1 rescales its disc and
  // the winner is chosen again (at most max_modulation_retries times; a disc already asked is
  // not asked again).
  std::optional<AttendedRegion> next();
  // Masks a disc given from outside (e.g. the converged region projected into this image).
  void inhibit(cv::Point2d center_image_px, double radius_image_px);
  // The inhibited SM becomes at least weight * map (CV_32FC1, map scale) everywhere: what map
  // holds stays attendable through the discs masked so far. The motion map's use: IOR masks
  // places, and an object moving through the place of a still one fixated before is not that one.
  void keepThroughIor(const cv::Mat& map, double weight);

  // The feature and colour patch of a region (of this scan path's maps).
  void patch(const AttendedRegion& region, FeaturePatch& out) const;
  // SM after the top-down gains so far (no IOR), map scale: the "modified SM" of Fig. 12.
  const cv::Mat& modifiedSaliency() const { return modified_; }
  // Modified SM with the IOR discs so far set to zero, map scale.
  const cv::Mat& inhibitedSaliency() const { return inhibited_; }
  double iorRadius() const { return ior_radius_px_; }  // image pixels
  int attendedCount() const { return rank_; }

 private:
  AttendedRegion candidateAt(cv::Point peak) const;
  // Asks the modulator's gain of region and applies it to the modified and inhibited SM inside
  // its disc; returns the gain.
  double modulate(const AttendedRegion& region, double radius_map);
  // Asks and applies the gains of the params_.modulation_candidates strongest candidates.
  void modulateCandidates(double radius_map);
  // IorShape::ProtoObject: zeroes the winner's proto-object (ScanPathParams::proto_object_share)
  // in the inhibited SM; peak is the winner's map pixel.
  void inhibitProtoObject(cv::Point peak);
  // Multiplies the map inside the IOR-sized disc by factor (CV_8UC1 maps: sets it to factor).
  void scaleDisc(cv::Mat& map, cv::Point2d center_map, double radius_map_x, float factor) const;

  const SaliencyMaps* maps_ = nullptr;
  ScanPathParams params_;
  RegionModulator* modulator_ = nullptr;
  cv::Mat modified_, inhibited_;
  cv::Mat modulated_mask_;        // CV_8UC1: discs whose gain was already applied
  cv::Mat candidates_;            // scratch: inhibited SM with the candidates asked so far masked
  cv::Mat proto_object_;          // scratch, CV_8UC1: the proto-object's pixels (flood fill)
  std::vector<cv::Point> flood_;  // scratch: the flood fill's pixels still to visit
  double ior_radius_px_ = 0;
  int rank_ = 0;
  FeaturePatch scratch_patch_;
};

// Convenience: the first count regions of a fresh scan path over maps.
std::vector<AttendedRegion> computeScanPath(const SaliencyMaps& maps, int count,
                                            const ScanPathParams& params,
                                            RegionModulator* modulator = nullptr);

}  // namespace smart
