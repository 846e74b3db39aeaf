#include "backends/backend_factory.h"

#include <cmath>
#include <random>

#include "backends/calibrated_head.h"
#include "calibration/calibration_file.h"
#include "core/error.h"
#include "serial_head.h"  // hw/serial
#include "sim/sim_head.h"
#include "sim/sim_stereo_source.h"
#include "sim/simulator_ground_truth.h"

namespace smart {
namespace {

Backend makeSimBackend(const BackendOptions& o) {
  require(!o.scene.empty(), "--backend sim needs --scene FILE");
  SimHeadOptions so;
  so.scene = o.scene;
  so.width = o.width;
  so.height = o.height;
  so.baseline_m = o.baseline;
  so.realtime = o.realtime;
  so.camera = o.camera;
  auto sim = std::make_unique<SimHead>(so);
  Backend b;
  b.kinematics = HeadKinematics(sim->mujoco().geometry());
  b.truth = std::make_unique<SimulatorGroundTruth>(sim->mujoco(), sim->cameras());
  b.world = &sim->mujoco();
  b.head = std::move(sim);
  return b;
}

Backend makeSerialBackend(const BackendOptions& o) {
  require(!o.port.empty(), "--backend serial needs --port DEV");
  SerialHeadOptions so;
  so.link.port = o.port;
  so.link.baud = o.baud;
  so.link.give_up = std::chrono::milliseconds(std::lround(1000 * o.link_give_up_s));
  so.baseline = o.baseline;
  so.cameras.width = o.width;
  so.cameras.height = o.height;
  Backend b;
  if (o.cameras == "sim") {
    // The scene rendered at the angles the firmware reports: its exact geometry, and the
    // simulator's ground truth at those angles.
    require(!o.scene.empty(), "cameras: --cameras sim needs --scene FILE");
    auto cameras =
        std::make_unique<SimStereoSource>(o.scene, o.width, o.height, o.baseline, o.camera);
    b.kinematics = HeadKinematics(cameras->world().geometry());
    b.truth = std::make_unique<SimulatorGroundTruth>(cameras->world(), cameras->cameras());
    b.world = &cameras->world();
    b.head = std::make_unique<SerialHead>(so, std::move(cameras));
    return b;
  }
  so.cameras.devices = o.cameras;
  HeadGeometry g;
  g.left_eye_offset.y() = 0.5 * o.baseline;
  g.right_eye_offset.y() = -0.5 * o.baseline;
  b.kinematics = HeadKinematics(g);
  b.head = makeSerialHead(so);
  return b;
}

// The head seen through its calibration: undistorted images, calibrated intrinsics, the
// calibrated baseline in the kinematics, encoder zero offsets.
Backend withCalibration(Backend b, const BackendOptions& o) {
  const StereoCalibration c = readCalibration(o.calibration);
  requireImageSize(c, o.width, o.height, o.calibration);
  auto head = std::make_unique<CalibratedHead>(std::move(b.head), c, o.width, o.height);
  HeadGeometry g = b.kinematics.geometry();
  g.left_eye_offset.y() = 0.5 * c.baseline();
  g.right_eye_offset.y() = -0.5 * c.baseline();
  b.kinematics = HeadKinematics(g);
  if (b.truth) b.truth = std::make_unique<CalibratedGroundTruth>(std::move(b.truth), *head);
  b.head = std::move(head);
  return b;
}

}  // namespace

BackendOptions evalBackendOptions(const std::string& scene, int width, int height, double baseline,
                                  const CameraModelParams& camera, const std::string& calibration,
                                  const std::string& serial_port, int baud) {
  BackendOptions bo;
  bo.scene = scene;
  bo.width = width;
  bo.height = height;
  bo.baseline = baseline;
  bo.camera = camera;
  bo.calibration = calibration;
  if (!serial_port.empty()) {
    bo.backend = "serial";
    bo.port = serial_port;
    bo.baud = baud;
    bo.cameras = "sim";
  }
  return bo;
}

Backend makeBackend(const BackendOptions& o) {
  if (o.backend != "sim" && o.backend != "serial")
    throw SmartError("unknown backend '" + o.backend + "' (sim or serial)");
  // A bad calibration file is refused before a scene is loaded or a port opened.
  if (!o.calibration.empty())
    requireImageSize(readCalibration(o.calibration), o.width, o.height, o.calibration);
  Backend b = o.backend == "sim" ? makeSimBackend(o) : makeSerialBackend(o);
  return o.calibration.empty() ? std::move(b) : withCalibration(std::move(b), o);
}

JointVector seededStartPose(uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto jitter = [&] { return (static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5) * 0.1; };
  // The order the four draws are made in is the compiler's (function arguments): GCC's, as every
  // recorded seeded run was made with. Kept so that those runs repeat.
  return JointVector(jitter(), 0.5 * jitter(), jitter(), jitter());
}

}  // namespace smart
