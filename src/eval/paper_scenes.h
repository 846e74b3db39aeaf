// Scenes and views for the paper's experiments (section 4.2): generated scenes written to a
// scratch folder, each rendered once from the head's rest pose with colour, depth and segmentation.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "calibration/frame_rectifier.h"
#include "head/stereo_frame.h"
#include "sim/mujoco_head.h"
#include "sim/scene_generator.h"
#include "sim/simulated_cameras.h"

namespace smart {

// A fresh folder under the system temp dir, removed (with its content) on destruction.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& prefix);
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Writes generateScene(options) to dir/name (the include path fixed up for dir) and returns it.
std::filesystem::path writeGeneratedScene(const std::filesystem::path& dir, const std::string& name,
                                          SceneGeneratorOptions options);

// One scene rendered from the rest pose (all joints 0): both eyes, colour + depth + segmentation.
// The images are owned here (saliency maps may keep headers of frame.left.color).
// Through a camera model (camera/camera_model.h) the images are those cameras' and the depth and
// segmentation follow their pixels; cameras->ray gives a pixel's ray through the true lens.
// With a calibration the images are rectified through it (FrameRectifier), as the closed loop
// sees a calibrated head: ray() then maps a pixel back to the raw image first.
struct RenderedView {
  std::unique_ptr<MujocoHead> head;
  std::unique_ptr<SimulatedCameras> cameras;  // renders head: declared after it
  std::unique_ptr<FrameRectifier> rectifier;  // null: the cameras' own images
  StereoFrame frame;
  // The ray (camera frame) through the image's pixel (u, v), continuous coordinates.
  Eigen::Vector3d ray(Eye eye, double u, double v) const;
};
RenderedView renderRestView(const std::filesystem::path& scene, int width, int height,
                            const CameraModelParams& camera = {},
                            const StereoCalibration* calibration = nullptr);

// The calibration file an evaluation's rest views are rectified through (none for ""), read and
// checked for the image size before any work (SmartError naming the file otherwise).
std::optional<StereoCalibration> readCalibrationFor(const std::string& file, int width, int height);

// The class of the object under the left image's pixel (x, y) ("" for background or outside).
std::string leftClassAt(const RenderedView& view, double x, double y);

// Checks an --out folder can be created and written (throws SmartError naming it otherwise), so
// that a long evaluation does not fail only at its end.
void requireWritableDir(const std::filesystem::path& dir, const std::string& what);

}  // namespace smart
