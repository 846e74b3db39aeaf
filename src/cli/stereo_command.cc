// `smart stereo`: landmark selection and verification on a fixed pair of photographs (parallel
// cameras, or any pair rectified by its calibration file): the verified landmarks with disparity
// and depth as JSON; --out adds an overlay PNG.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "calibration/calibration_file.h"
#include "calibration/stereo_calibration.h"
#include "cli/commands.h"
#include "cli/config_option.h"
#include "cli/json_numbers.h"
#include "cli/validators.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image_io.h"
#include "head/head_defaults.h"
#include "saliency/saliency_params.h"
#include "saliency/scan_path_drawing.h"
#include "stereo/fixed_pair.h"

namespace smart::cli {
namespace {

struct StereoArgs {
  std::string left, right, out, model = "icos-ica", config, calibration;
  FixedPairOptions pair;
};

// Both images side by side, each with its SM blended in and the landmarks numbered.
cv::Mat overlay(const cv::Mat& left, const cv::Mat& right, const FixedPairResult& r) {
  cv::Mat canvas(left.rows, 2 * left.cols, CV_8UC3);
  const cv::Mat images[2] = {left, right};
  for (int e = 0; e < 2; ++e) {
    cv::Mat half = canvas(cv::Rect(e * left.cols, 0, left.cols, left.rows));
    cv::Mat sm;
    cv::applyColorMap(mapToImage8(r.maps[e].saliency, left.size()), sm, cv::COLORMAP_JET);
    cv::addWeighted(images[e], 0.7, sm, 0.3, 0, half);
    for (size_t i = 0; i < r.landmarks.size(); ++i) {
      const cv::Point2d p = r.landmarks[i].landmark.position[e];
      const cv::Point c(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
      cv::drawMarker(half, c, {0, 255, 255}, cv::MARKER_CROSS, 12, 2);
      cv::putText(half, std::to_string(i + 1), c + cv::Point(6, -6), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                  {0, 255, 255}, 1, cv::LINE_AA);
    }
  }
  return canvas;
}

void runStereo(const CLI::App& cmd, StereoArgs a) {
  // The configuration's saliency, landmark and search keys where no flag says otherwise.
  SmartConfig config = loadConfigOption(a.config);
  resolveSaliencyFlags(cmd, config, a.model, "");
  if (given(cmd, "--baseline")) config.head.baseline_m = a.pair.baseline_m;
  if (given(cmd, "--epipolar-tolerance"))
    config.vergence.landmark.epipolar_tolerance_px = a.pair.landmark.epipolar_tolerance_px;
  a.pair.baseline_m = config.head.baseline_m;
  a.pair.landmark = config.vergence.landmark;
  a.pair.search_regions = config.vergence.search.regions;
  a.pair.object_window_ior_radii = config.vergence.aim.object_window_ior_radii;
  cv::Mat left = readColorImage(a.left, kMinSaliencyImageSide, kMaxSaliencyImagePixels);
  cv::Mat right = readColorImage(a.right, kMinSaliencyImageSide, kMaxSaliencyImagePixels);
  require(left.size() == right.size(),
          a.left + " is " + std::to_string(left.cols) + "x" + std::to_string(left.rows) + " but " +
              a.right + " is " + std::to_string(right.cols) + "x" + std::to_string(right.rows) +
              ": a stereo pair has one size");
  if (!a.calibration.empty()) {
    // Rectified by the calibration (cv::stereoRectify): undistorted, rows made epipolar lines,
    // one focal length; the baseline is the calibration's |T|.
    const StereoCalibration c = readCalibration(a.calibration);
    requireImageSize(c, left.cols, left.rows, a.calibration);
    const RectifiedPair rectified = rectifyPhotographPair(c, left, right);
    a.pair.baseline_m = rectified.baseline_m;
    a.pair.hfov_deg = rectified.hfov_deg;
  }
  const FixedPairResult r = findFixedPairLandmarks(left, right, a.pair, config.saliency);

  nlohmann::ordered_json landmarks = nlohmann::ordered_json::array();
  for (size_t i = 0; i < r.landmarks.size(); ++i) {
    const StereoLandmark& l = r.landmarks[i].landmark;
    landmarks.push_back({{"index", i},
                         {"master", std::string(kEyeNames[static_cast<int>(l.master)])},
                         {"left", {rounded(l.position[0].x, 100), rounded(l.position[0].y, 100)}},
                         {"right", {rounded(l.position[1].x, 100), rounded(l.position[1].y, 100)}},
                         {"disparity_px", rounded(r.landmarks[i].disparity_px, 1000)},
                         {"depth_m", rounded(l.point.depth_m, 1e4)},
                         {"z_m", rounded(r.landmarks[i].z_m, 1e4)},
                         {"ncc", rounded(l.ncc, 1000)},
                         {"saliency", rounded(l.saliency, 1e4)},
                         {"stereo_saliency", rounded(l.stereo_saliency, 1e4)}});
  }
  const nlohmann::ordered_json result = {{"left", a.left},
                                         {"right", a.right},
                                         {"width", left.cols},
                                         {"height", left.rows},
                                         {"calibration", a.calibration},
                                         {"baseline_m", a.pair.baseline_m},
                                         {"hfov_deg", a.pair.hfov_deg},
                                         {"focal_px", rounded(r.camera.fx, 1000)},
                                         {"landmarks", landmarks},
                                         {"rejected_candidates", r.rejected.size()}};
  if (!a.out.empty()) {
    const std::filesystem::path out(a.out);
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    require(!ec, out.string() + ": cannot create the output folder (" + ec.message() + ")");
    writePngAtomically(out / "landmarks.png", overlay(left, right, r));
    writeTextAtomically(out / "landmarks.json", result.dump(2) + "\n");
  }
  std::cout << result.dump() << "\n";
}

}  // namespace

void registerStereoCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "stereo", "Verified stereo landmarks, disparity and depth of a fixed pair of photographs");
  auto args = std::make_shared<StereoArgs>();
  cmd->add_option("--left", args->left, "Left image")->required();
  cmd->add_option("--right", args->right, "Right image")->required();
  cmd->add_option("--baseline", args->pair.baseline_m, "Distance between the cameras, m")
      ->default_val(kDefaultBaselineM);
  cmd->add_option("--hfov", args->pair.hfov_deg, "Horizontal field of view, degrees")
      ->default_val(50.0);
  cmd->add_option("--landmarks", args->pair.landmarks, "Verified landmarks wanted")
      ->default_val(5)
      ->check(atLeast(1));
  addCalibrationOption(*cmd, args->calibration,
                       "the pair is rectified by it, and its focal length and baseline replace "
                       "--hfov and --baseline");
  cmd->add_option("--epipolar-tolerance", args->pair.landmark.epipolar_tolerance_px,
                  "How far (px) a match may lie from its epipolar line: raise it for a pair that "
                  "is not rectified")
      ->default_val(args->pair.landmark.epipolar_tolerance_px);
  cmd->add_option("--model", args->model, "Saliency model: ico, icos, icos-ica")
      ->default_val("icos-ica");
  cmd->add_option("--out", args->out, "Folder for landmarks.png and landmarks.json")
      ->check(outputFolder());
  addConfigOption(*cmd, args->config);
  cmd->callback([cmd, args] { runStereo(*cmd, *args); });
}

}  // namespace smart::cli
