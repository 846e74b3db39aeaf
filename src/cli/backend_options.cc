#include "cli/backend_options.h"

#include "cli/config_option.h"
#include "head/head_defaults.h"

namespace smart {

void addBackendOptions(CLI::App& cmd, BackendOptions& o) {
  cmd.add_option("--backend", o.backend, "Head backend: sim (MuJoCo) or serial (real firmware)")
      ->default_val("sim");
  cmd.add_option("--scene", o.scene, "Scene MJCF file (includes models/smart_head.xml)");
  cmd.add_option("--width", o.width, "Image width in pixels")->default_val(kDefaultImageWidth);
  cmd.add_option("--height", o.height, "Image height in pixels")->default_val(kDefaultImageHeight);
  cmd.add_option("--baseline", o.baseline, "Distance between the eyes, m")
      ->default_val(kDefaultBaselineM);
  cmd.add_flag("--realtime", o.realtime, "Run the simulation no faster than real time");
  cmd.add_option("--port", o.port, "Serial device of the head (--backend serial)");
  cmd.add_option("--baud", o.baud, "Serial baud rate")->default_val(kDefaultBaud);
  cmd.add_option("--link-give-up", o.link_give_up_s,
                 "Serial: seconds a link that stopped answering is tried again before the run "
                 "ends (outages shorter than this are logged and the loop resumes)")
      ->default_val(o.link_give_up_s)
      ->check(CLI::Range(0.0, 3600.0));
  cmd.add_option("--cameras", o.cameras,
                 "Cameras of the serial backend: sim (render --scene at the encoder angles) or "
                 "LEFT,RIGHT video devices")
      ->default_val("sim");
  cli::addCalibrationOption(cmd, o.calibration,
                            "undistorted images, calibrated intrinsics, baseline and encoder zero "
                            "offsets");
}

}  // namespace smart
