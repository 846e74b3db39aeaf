// `smart config [--config FILE] [--camera PRESET|FILE] [--json]`: the effective configuration,
// every key with its default (or the file's value), as commented JSON that `--config` reads back.
#include <iostream>

#include "cli/commands.h"
#include "cli/config_option.h"

namespace smart::cli {

void registerConfigCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "config", "Print the effective configuration: every key, its value and what it means");
  auto path = std::make_shared<std::string>();
  auto json_only = std::make_shared<bool>(false);
  addConfigOption(*cmd, *path);
  auto camera = std::make_shared<CameraModelFlags>();
  addCameraModelOption(*cmd, *camera);
  cmd->add_flag("--json", *json_only, "Plain JSON without the comments");
  cmd->callback([cmd, path, json_only, camera] {
    SmartConfig c = loadConfigOption(*path);
    resolveCameraModelFlag(*cmd, c, *camera);
    if (*json_only)
      std::cout << configJson(c).dump(2) << "\n";
    else
      std::cout << describeConfig(c);
  });
}

}  // namespace smart::cli
