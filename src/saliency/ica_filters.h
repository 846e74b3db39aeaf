// IcaFilters: the learned ICA filters of Eq. 1 (one k x k filter per feature map I, O, S, C and
// component) and their versioned, checksummed file (JSON). Input/output: the filter file.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>

namespace smart {

inline constexpr int kIcaFilterFileVersion = 1;
inline constexpr int kIcaChannels = 4;  // order I, O, S, C (the paper's Fig. 5)

struct IcaFilters {
  int patch_size = 0;  // k (odd), in map pixels
  // unmixing: components x (kIcaChannels * k * k); row i is the filter bank ICs_i, channel-major,
  // each channel's k x k filter row-major. mean: the training patches' mean (subtracted first).
  Eigen::MatrixXf unmixing;
  Eigen::VectorXf mean;
  // Divides the raw Eq. 1 response so that SM is about [0, 1] on the training images.
  double response_scale = 1.0;
  std::string trained_on;  // free text: what the filters were learned from

  int components() const { return static_cast<int>(unmixing.rows()); }
  int patchDimension() const { return kIcaChannels * patch_size * patch_size; }
};

// Writes atomically; throws SmartError when the filters are inconsistent or the file fails.
void writeIcaFilters(const std::filesystem::path& path, const IcaFilters& filters);
// Throws SmartError with one line naming the file and the bad field (missing, wrong version,
// wrong size, checksum mismatch, not JSON, a coefficient that is not finite or out of range, a
// filter of zeros, a response scale out of range).
IcaFilters readIcaFilters(const std::filesystem::path& path);

// Ranges a filter file's numbers must lie in (trained filters are within about 10 and their
// response scale about 30; see docs/SALIENCY.md).
inline constexpr double kMaxIcaCoefficient = 1e6;
inline constexpr double kMinIcaResponseScale = 1e-6, kMaxIcaResponseScale = 1e6;

// The checksum a filter file stores for its "filters" payload (JSON text): for tools and tests
// that edit a file on purpose.
std::string icaFilterChecksum(const std::string& payload_json);

// projectDataDir()/models/ica_filters_default.json
std::filesystem::path defaultIcaFilterFile();

}  // namespace smart
