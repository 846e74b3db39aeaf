#include "eval/paper_scenes.h"

#include <unistd.h>

#include <atomic>

#include "attention/scan_path_training.h"
#include "calibration/calibration_file.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image_io.h"
#include "sim/ground_truth.h"

namespace smart {

namespace fs = std::filesystem;

ScratchDir::ScratchDir(const std::string& prefix) {
  static std::atomic<int> counter{0};
  path_ = fs::temp_directory_path() /
          (prefix + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  fs::remove_all(path_);
  fs::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

fs::path writeGeneratedScene(const fs::path& dir, const std::string& name,
                             SceneGeneratorOptions options) {
  const fs::path file = dir / name;
  options.head_include = headIncludePathFor(file, headModelFile());
  writeTextAtomically(file, generateScene(options));
  return file;
}

RenderedView renderRestView(const fs::path& scene, int width, int height,
                            const CameraModelParams& camera, const StereoCalibration* calibration) {
  RenderedView view;
  view.head = std::make_unique<MujocoHead>(scene);
  view.head->setPose(JointVector::Zero());
  view.cameras = std::make_unique<SimulatedCameras>(*view.head, width, height, camera);
  view.cameras->grab(view.frame, kRenderAll);
  if (calibration) {
    view.rectifier = std::make_unique<FrameRectifier>(*calibration, width, height);
    view.rectifier->apply(view.frame);
  }
  return view;
}

Eigen::Vector3d RenderedView::ray(Eye eye, double u, double v) const {
  if (!rectifier) return cameras->ray(eye, u, v);
  const Eigen::Vector2d raw = rectifier->rawPixel(eye, u, v);
  return cameras->ray(eye, raw.x(), raw.y());
}

std::optional<StereoCalibration> readCalibrationFor(const std::string& file, int width,
                                                    int height) {
  if (file.empty()) return std::nullopt;
  StereoCalibration c = readCalibration(file);
  requireImageSize(c, width, height, file);
  return c;
}

std::string leftClassAt(const RenderedView& view, double x, double y) {
  return objectClassAt(view.frame.left, *view.head, x, y);
}

void requireWritableDir(const fs::path& dir, const std::string& what) {
  require(!dir.empty(), what + ": --out must name a folder");
  std::error_code ec;
  fs::create_directories(dir, ec);
  require(!ec && fs::is_directory(dir),
          what + ": cannot create the output folder " + dir.string() + " (" + ec.message() + ")");
  const fs::path probe = dir / ".write-probe";
  try {
    writeTextAtomically(probe, "");
  } catch (const SmartError&) {
    throw SmartError(what + ": the output folder " + dir.string() + " is not writable");
  }
  fs::remove(probe, ec);
}

}  // namespace smart
