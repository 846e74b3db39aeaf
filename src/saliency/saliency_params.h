// SaliencyParams: the settings of the bottom-up static saliency map (paper section 2.2) and of
// its scan path, each with a documented default. Input: none; used by SaliencyMapBuilder, ScanPath.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace smart {

// The three integration models of the paper's Fig. 11 and Table 1.
enum class SaliencyModel {
  Ico,     // SM = (I + C + O) / 3
  Icos,    // SM = (I + C + O + S) / 4
  IcosIca  // SM = Eq. 1: sum over channels of the feature maps convolved with ICA filters
};

// "ico", "icos", "icos-ica"; parseSaliencyModel throws SmartError naming the bad text.
std::string_view saliencyModelName(SaliencyModel model);
SaliencyModel parseSaliencyModel(std::string_view name);

// Largest input the builder accepts: 4096 x 4096 pixels (16.8 MP, about 1 GB of float buffers
// at the finest levels would be needed beyond this). Smallest side: 16 pixels, so that the six
// pyramid levels stay at least 1 pixel wide.
inline constexpr long kMaxSaliencyImagePixels = 4096L * 4096L;
inline constexpr int kMinSaliencyImageSide = 16;

// What inhibition of return masks once a region has won.
enum class IorShape {
  Disc,        // a disc of ScanPathParams::ior_radius_fraction around the winner (the paper's IOR)
  ProtoObject  // that disc and the winner's proto-object (Walther & Koch 2006; not in the paper)
};

// "disc", "proto-object"; parseIorShape throws SmartError naming the bad text.
std::string_view iorShapeName(IorShape shape);
IorShape parseIorShape(std::string_view name);

struct ScanPathParams {
  // IOR disc radius as a fraction of the smaller image side (Itti-Koch toolkits use about 1/6).
  double ior_radius_fraction = 1.0 / 6.0;
  IorShape ior_shape = IorShape::Disc;
  // IorShape::ProtoObject: the proto-object is the 4-connected region around the winner of the
  // winning conspicuity map (the one of I, O, S, C largest at the winner) at or above this share
  // of that map's value at the winner.
  double proto_object_share = 0.5;
  // Winner-take-all stops when the best remaining (modified, inhibited) SM value is <= this.
  double min_saliency = 1e-4;
  // Top-down modulation: how many times one next() may rescale a candidate and choose again.
  int max_modulation_retries = 8;
  // Top-down modulation: before each winner-take-all, the gains of this many of the strongest
  // candidates (successive maxima of the inhibited SM, each masked by its disc) are asked and
  // applied, so that a preferred region can overtake a more salient neutral one (paper section
  // 3). 0: only the current winner is asked.
  int modulation_candidates = 8;
};

// The motion conspicuity map (not in the paper; docs/SALIENCY.md): how much the image changed over
// the last baseline_s once the eyes' and the neck's own rotation is undone, centre-surround
// differenced and normalised like the other features, and added to SM so that a moving object
// draws attention. Off by default (issue 5's figures are of the paper's static map).
struct MotionParams {
  bool enabled = false;
  // SM += weight * M (M in [0, 1], as the other conspicuity maps).
  double weight = 1.0;
  // The frames compared with are the newest at least baseline_s and 2 baseline_s older than the
  // current one, at most max_age_s older; without them there is no motion map (zeros).
  double baseline_s = 0.1;
  double max_age_s = 0.3;
  // Intensity changes (of the [0, 1] intensity) up to this are noise and shading, and up to
  // registration_px map pixels times the intensity gradient what the rotation's undoing leaves
  // at edges (resampling, the neck's parallax, aliasing): both are subtracted before the CSD&N.
  double min_difference = 0.03;
  double registration_px = 0.5;
  // The head's neck and tilt move the eyes' optical centres, and a pure rotation cannot undo the
  // parallax that leaves between near and far things (1 cm makes 0.5 degree between 0.8 and 3 m):
  // a frame taken farther than this from the current optical centre is no reference.
  double max_translation_m = 0.002;
  // A change this much above min_difference, or more, gives the full map; a smaller one scales
  // it down in proportion (N(.) alone would make the faintest change a peak of 1).
  double full_difference = 0.15;
};

struct SaliencyParams {
  SaliencyModel model = SaliencyModel::IcosIca;
  // ICA filter file for IcosIca; empty = defaultIcaFilterFile() (models/ica_filters_default.json).
  std::filesystem::path ica_filter_file;
  // Gate the symmetry network's axes by figure and ground (SymmetryNetwork::compute): not in the
  // paper; off by default. The shipped ICA filters are learned on ungated maps (docs/SALIENCY.md).
  bool symmetry_figure_gate = false;
  ScanPathParams scan_path;
  MotionParams motion;
};

}  // namespace smart
