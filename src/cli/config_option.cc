#include "cli/config_option.h"

namespace smart::cli {

void addConfigOption(CLI::App& cmd, std::string& path) {
  cmd.add_option("--config", path,
                 "Configuration file (JSON; `smart config` prints every key); flags override it")
      ->check(CLI::ExistingFile);
}

SmartConfig loadConfigOption(const std::string& path) {
  return path.empty() ? SmartConfig{} : loadConfig(path);
}

void resolveCameraFlags(const CLI::App& cmd, SmartConfig& config, int& width, int& height,
                        double* baseline) {
  if (given(cmd, "--width")) config.camera.width = width;
  if (given(cmd, "--height")) config.camera.height = height;
  width = config.camera.width;
  height = config.camera.height;
  if (!baseline) return;
  if (given(cmd, "--baseline")) config.head.baseline_m = *baseline;
  *baseline = config.head.baseline_m;
}

void addCalibrationOption(CLI::App& cmd, std::string& file, const std::string& what) {
  cmd.add_option("--calibration", file, "Calibration file (smart calibrate): " + what)
      ->check(CLI::ExistingFile);
}

void addCameraModelOption(CLI::App& cmd, CameraModelFlags& flags) {
  cmd.add_option("--camera", flags.spec,
                 "Camera model of the simulated eyes: ideal, typical, harsh, or a JSON file of "
                 "camera.model's keys (docs/CAMERAS.md)");
  cmd.add_option("--camera-seed", flags.seed, "Seed of the camera pair's draw (camera.model.seed)");
}

void resolveCameraModelFlag(const CLI::App& cmd, SmartConfig& config,
                            const CameraModelFlags& flags) {
  if (given(cmd, "--camera")) config.camera.model = loadCameraModel(flags.spec);
  if (given(cmd, "--camera-seed")) config.camera.model.seed = flags.seed;
}

void resolveSaliencyFlags(const CLI::App& cmd, SmartConfig& config, const std::string& model,
                          const std::string& filters) {
  if (given(cmd, "--model")) config.saliency.model = parseSaliencyModel(model);
  if (given(cmd, "--filters")) config.saliency.ica_filter_file = filters;
}

}  // namespace smart::cli
