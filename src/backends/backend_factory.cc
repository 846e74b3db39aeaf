#include "backends/backend_factory.h"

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
  auto sim = std::make_unique<SimHead>(so);
  Backend b;
  b.kinematics = HeadKinematics(sim->mujoco().geometry());
  b.truth = std::make_unique<SimulatorGroundTruth>(sim->mujoco(), sim->renderer());
  b.world = &sim->mujoco();
  b.head = std::move(sim);
  return b;
}

Backend makeSerialBackend(const BackendOptions& o) {
  require(!o.port.empty(), "--backend serial needs --port DEV");
  SerialHeadOptions so;
  so.link.port = o.port;
  so.link.baud = o.baud;
  so.baseline = o.baseline;
  so.cameras.width = o.width;
  so.cameras.height = o.height;
  Backend b;
  if (o.cameras == "sim") {
    // The scene rendered at the angles the firmware reports: its exact geometry, and the
    // simulator's ground truth at those angles.
    require(!o.scene.empty(), "cameras: --cameras sim needs --scene FILE");
    auto cameras = std::make_unique<SimStereoSource>(o.scene, o.width, o.height, o.baseline);
    b.kinematics = HeadKinematics(cameras->world().geometry());
    b.truth = std::make_unique<SimulatorGroundTruth>(cameras->world(), cameras->renderer());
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

}  // namespace

Backend makeBackend(const BackendOptions& o) {
  if (o.backend == "sim") return makeSimBackend(o);
  if (o.backend == "serial") return makeSerialBackend(o);
  throw SmartError("unknown backend '" + o.backend + "' (sim or serial)");
}

}  // namespace smart
