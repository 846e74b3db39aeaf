// `smart view`: the closed loop live in a window: the scene from a free camera, both eyes, their
// saliency maps with the scan path and the landmark, the depth estimate; keys to pause, step,
// reset, take screenshots and train the preference memory on the attended region.
#include <cstdio>

#include "cli/backend_options.h"
#include "cli/commands.h"
#include "cli/config_option.h"
#include "core/error.h"
#include "viewer/viewer_app.h"

namespace smart::cli {
namespace {

struct ViewArgs {
  BackendOptions backend;
  CameraModelFlags camera;
  std::string memory, model = "icos-ica", filters, script, screenshot_dir = ".", config;
  bool speak = false;
  double fps = 20;
};

void runView(const CLI::App& cmd, ViewArgs a) {
  // Before anything is loaded: without a display there is nothing to show.
  requireDisplay();
  SmartConfig config = loadConfigOption(a.config);
  resolveCameraFlags(cmd, config, a.backend.width, a.backend.height, &a.backend.baseline);
  resolveCameraModelFlag(cmd, config, a.camera);
  a.backend.camera = config.camera.model;
  resolveSaliencyFlags(cmd, config, a.model, a.filters);
  ViewerOptions o;
  o.saliency = config.saliency;
  o.vergence = config.vergence;
  o.memory_art = config.memory.art;
  o.memory_gain = config.memory.gain;
  o.memory = a.memory;
  o.speak = a.speak;
  o.script = a.script;
  o.screenshot_dir = a.screenshot_dir;
  o.display_fps = a.fps;
  Backend backend = makeBackend(a.backend);
  const RunSummary s = runViewer(*backend.head, backend.kinematics, backend.world, o);
  backend.head->stop();
  std::printf("%d fixations, %d rejected, %d abandoned in %d control frames\n", s.fixations,
              s.rejections, s.abandoned, s.frames);
}

}  // namespace

void registerViewCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "view", "The closed loop live in a window (needs a display; headless: smart run --record)");
  auto args = std::make_shared<ViewArgs>();
  addBackendOptions(*cmd, args->backend);
  cmd->add_option("--memory", args->memory,
                  "Preference memory: trained by the p/x keys and the answers, saved on exit "
                  "(created when missing)");
  cmd->add_flag("--speak", args->speak,
                "Ask about each fixation through espeak-ng; answer y, n or Enter at the terminal");
  cmd->add_option("--script", args->script,
                  "Actions instead of keys, ;-separated: step [N], reset, overlays, prefer, "
                  "refuse, camera, screenshot FILE, answer TEXT, quit (starts paused)");
  cmd->add_option("--screenshot-dir", args->screenshot_dir, "Folder for the s key's screenshots")
      ->default_val(".");
  cmd->add_option("--fps", args->fps,
                  "Window refreshes per second at most while the loop runs (paused: every change)")
      ->check(CLI::Range(1.0, 240.0))
      ->default_val(20);
  cmd->add_option("--model", args->model, "Saliency model: ico, icos, icos-ica")
      ->check(CLI::IsMember({"ico", "icos", "icos-ica"}))
      ->default_val("icos-ica");
  cmd->add_option("--filters", args->filters,
                  "ICA filter file (default: models/ica_filters_default)");
  addConfigOption(*cmd, args->config);
  addCameraModelOption(*cmd, args->camera);
  cmd->callback([cmd, args] { runView(*cmd, *args); });
}

}  // namespace smart::cli
