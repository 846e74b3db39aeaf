// `smart render`: renders the head's stereo pair of a scene at given joint angles and writes
// colour, depth (16-bit mm), segmentation (16-bit object ids) and camera.json; with a camera
// model (--camera typical), the images as those cameras deliver them and their true parameters.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/validators.h"
#include "config/smart_config.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image_io.h"
#include "head/head_defaults.h"
#include "sim/egl_context.h"
#include "sim/mujoco_head.h"
#include "sim/simulated_cameras.h"

namespace smart::cli {
namespace {

struct RenderArgs {
  std::string scene, out, joints;
  int width = kDefaultImageWidth, height = kDefaultImageHeight;
  double baseline = kDefaultBaselineM;
  std::string camera = "ideal";
  uint64_t camera_seed = 0;
};

nlohmann::json poseJson(const Eigen::Isometry3d& pose) {
  nlohmann::json rotation = nlohmann::json::array();
  for (int r = 0; r < 3; ++r)
    rotation.push_back({pose.linear()(r, 0), pose.linear()(r, 1), pose.linear()(r, 2)});
  const auto& t = pose.translation();
  return {{"position", {t.x(), t.y(), t.z()}}, {"rotation", rotation}};
}

nlohmann::json cameraJson(const EyeImage& eye) {
  const PinholeCamera& c = eye.camera;
  return {{"width", c.width},
          {"height", c.height},
          {"fx", c.fx},
          {"fy", c.fy},
          {"cx", c.cx},
          {"cy", c.cy},
          {"hfov_deg", c.horizontalFov() * 180 / M_PI},
          {"vfov_deg", c.verticalFov() * 180 / M_PI},
          {"world_T_camera", poseJson(eye.world_T_camera)}};
}

cv::Mat depthMillimetres(const cv::Mat& depth_m) {
  cv::Mat mm;
  depth_m.convertTo(mm, CV_16UC1, 1000.0);  // saturates at 65.535 m
  return mm;
}

void runRender(const RenderArgs& a) {
  checkOutputFolder(a.out, "--out");
  MujocoHead head(a.scene);
  head.setBaseline(a.baseline);
  if (!a.joints.empty()) head.setPose(parseJointVector(a.joints));
  CameraModelParams model = loadCameraModel(a.camera);
  if (a.camera_seed != 0) model.seed = a.camera_seed;
  namespace fs = std::filesystem;
  const fs::path out(a.out);
  EglContext& gl = sharedEglContext();
  SimulatedCameras cameras(head, a.width, a.height, model);
  StereoFrame frame;
  cameras.grab(frame, kRenderAll);

  // All seven files or none: a bad target (a folder named right.png) leaves the others as they
  // were.
  std::vector<std::pair<fs::path, std::string>> files;
  for (Eye e : {Eye::Left, Eye::Right}) {
    const std::string n(kEyeNames[static_cast<int>(e)]);
    files.emplace_back(out / (n + ".png"), encodePng(frame.eye(e).color));
    files.emplace_back(out / (n + "_depth.png"), encodePng(depthMillimetres(frame.eye(e).depth)));
    files.emplace_back(out / (n + "_seg.png"), encodePng(frame.eye(e).segmentation));
  }
  nlohmann::json joints;
  const JointVector q = head.jointAngles();
  for (int i = 0; i < kHeadJointCount; ++i) joints[std::string(kHeadJointNames[i])] = q[i];
  nlohmann::json objects = nlohmann::json::array();
  for (const SceneObject& o : head.objects())
    objects.push_back({{"id", o.id}, {"name", o.name}, {"class", o.object_class}});
  nlohmann::json info = {
      {"scene", a.scene},
      {"time_s", frame.time},
      {"baseline_m", head.baseline()},
      {"joints_rad", joints},
      {"camera_frame", "x right, y down, z forward (OpenCV); world_T_camera maps camera to world"},
      {"depth_png", "uint16 millimetres along the optical axis"},
      {"seg_png", "uint16 object id (see objects); 0 = floor, walls, sky, head"},
      {"cameras", {{"left", cameraJson(frame.left)}, {"right", cameraJson(frame.right)}}},
      {"objects", objects}};
  // The cameras' true parameters (ground truth stays geometric: depth and segmentation are the
  // scene's, remapped through the lens to the pixels of the delivered images).
  if (const CameraPairTruth* t = cameras.truth()) info["camera_model"] = toJson(*t);
  files.emplace_back(out / "camera.json", info.dump(2) + "\n");
  writeFilesAtomically(files);
  std::cout << "rendered " << a.width << "x" << a.height << " stereo pair of " << a.scene
            << " (EGL " << gl.platform() << ") into " << out.string()
            << ": left.png right.png left_depth.png right_depth.png left_seg.png right_seg.png "
               "camera.json\n";
}

}  // namespace

void registerRenderCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("render", "Render the head's stereo pair of a scene");
  auto args = std::make_shared<RenderArgs>();
  cmd->add_option("--scene", args->scene, "Scene MJCF file (includes models/smart_head.xml)")
      ->required();
  cmd->add_option("--out", args->out, "Output folder")->required()->check(outputFolder());
  cmd->add_option("--width", args->width, "Image width in pixels")->default_val(kDefaultImageWidth);
  cmd->add_option("--height", args->height, "Image height in pixels")
      ->default_val(kDefaultImageHeight);
  cmd->add_option("--joints", args->joints,
                  "Joint angles in radians: NP,NT,LP,RP or name=rad,... (neck_pan, neck_tilt, "
                  "left_eye_pan, right_eye_pan)");
  cmd->add_option("--baseline", args->baseline, "Distance between the eyes, m")
      ->default_val(kDefaultBaselineM);
  cmd->add_option("--camera", args->camera,
                  "Camera model: ideal, typical, harsh or a JSON file of camera.model's keys")
      ->default_val("ideal");
  cmd->add_option("--camera-seed", args->camera_seed,
                  "Seed of the camera pair's draw (0: the model's own seed)");
  cmd->callback([args] { runRender(*args); });
}

}  // namespace smart::cli
