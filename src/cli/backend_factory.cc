#include "cli/backend_factory.h"

#include "core/error.h"
#include "serial_head.h"  // hw/serial
#include "sim/ground_truth.h"
#include "sim/sim_head.h"

namespace smart {
namespace {

// The simulator's ground truth of each fixation: world is posed at the frame's joint angles.
void addGroundTruth(Backend& b, const MujocoHead& world, const BackendOptions& o) {
  b.truth = simulatorTruth(world);
  b.right_object = simulatorRightObject(world);
  b.region_object = simulatorRegionObject(world, o.width, o.height);
}

}  // namespace

void addBackendOptions(CLI::App& cmd, BackendOptions& o) {
  cmd.add_option("--backend", o.backend, "Head backend: sim (MuJoCo) or serial (real firmware)")
      ->default_val("sim");
  cmd.add_option("--scene", o.scene, "Scene MJCF file (includes models/smart_head.xml)");
  cmd.add_option("--width", o.width, "Image width in pixels")->default_val(320);
  cmd.add_option("--height", o.height, "Image height in pixels")->default_val(240);
  cmd.add_option("--baseline", o.baseline, "Distance between the eyes, m")->default_val(0.12);
  cmd.add_flag("--realtime", o.realtime, "Run the simulation no faster than real time");
  cmd.add_option("--port", o.port, "Serial device of the head (--backend serial)");
  cmd.add_option("--baud", o.baud, "Serial baud rate")->default_val(57600);
  cmd.add_option("--cameras", o.cameras,
                 "Cameras of the serial backend: sim (render --scene at the encoder angles) or "
                 "LEFT,RIGHT video devices")
      ->default_val("sim");
}

Backend makeBackend(const BackendOptions& o) {
  Backend b;
  if (o.backend == "sim") {
    require(!o.scene.empty(), "--backend sim needs --scene FILE");
    SimHeadOptions so;
    so.scene = o.scene;
    so.width = o.width;
    so.height = o.height;
    so.baseline_m = o.baseline;
    so.realtime = o.realtime;
    auto sim = std::make_unique<SimHead>(so);
    b.sim = sim.get();
    b.kinematics = HeadKinematics(sim->mujoco().geometry());
    addGroundTruth(b, sim->mujoco(), o);
    b.head = std::move(sim);
    return b;
  }
  if (o.backend == "serial") {
    require(!o.port.empty(), "--backend serial needs --port DEV");
    SerialHeadOptions so;
    so.link.port = o.port;
    so.link.baud = o.baud;
    so.cameras.cameras = o.cameras;
    so.cameras.scene = o.scene;
    so.cameras.width = o.width;
    so.cameras.height = o.height;
    so.cameras.baseline = o.baseline;
    so.baseline = o.baseline;
    std::unique_ptr<SerialHead> serial = makeSerialHead(so);
    if (const MujocoHead* world = serial->simulatedWorld()) {
      // --cameras sim: the rendered head's exact geometry, and the simulator's ground truth at
      // the angles the firmware reported.
      b.kinematics = HeadKinematics(world->geometry());
      addGroundTruth(b, *world, o);
    } else {
      HeadGeometry g;
      g.left_eye_offset.y() = 0.5 * o.baseline;
      g.right_eye_offset.y() = -0.5 * o.baseline;
      b.kinematics = HeadKinematics(g);
    }
    b.head = std::move(serial);
    return b;
  }
  throw SmartError("unknown backend '" + o.backend + "' (sim or serial)");
}

}  // namespace smart
