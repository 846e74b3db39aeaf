// `--config FILE` on a subcommand: the configuration file a command starts from; its own flags,
// when given, override the file's keys. `smart config` prints the effective configuration.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "config/smart_config.h"

namespace smart::cli {

void addConfigOption(CLI::App& cmd, std::string& path);
// The file's configuration, or every default when path is empty (SmartError for a bad file).
SmartConfig loadConfigOption(const std::string& path);
// Whether the command line gave this flag (so that it overrides the configuration file).
// A flag the command does not have was not given.
inline bool given(const CLI::App& cmd, const std::string& flag) {
  const CLI::Option* o = cmd.get_option_no_throw(flag);
  return o && o->count() > 0;
}
// The image size and baseline: the flags --width, --height, --baseline where given (they then
// go into config too), else the configuration's.
void resolveCameraFlags(const CLI::App& cmd, SmartConfig& config, int& width, int& height,
                        double* baseline = nullptr);
// --camera PRESET|FILE and --camera-seed N: the simulated eyes' camera model (config section
// camera.model; ideal, typical, harsh, or a JSON file of its keys).
struct CameraModelFlags {
  std::string spec;
  uint64_t seed = 0;
};
void addCameraModelOption(CLI::App& cmd, CameraModelFlags& flags);
// Where given, into config.camera.model (SmartError for an unknown preset or a bad file).
void resolveCameraModelFlag(const CLI::App& cmd, SmartConfig& config,
                            const CameraModelFlags& flags);
// --calibration FILE (an existing file; smart calibrate's), explained by `what` in --help.
void addCalibrationOption(CLI::App& cmd, std::string& file, const std::string& what);
// --model and --filters where given, into config's saliency section.
void resolveSaliencyFlags(const CLI::App& cmd, SmartConfig& config, const std::string& model,
                          const std::string& filters);

}  // namespace smart::cli
