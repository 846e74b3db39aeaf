// `smart train`: trains the preference/refusal memory (paper section 2.3, Fig. 12 (a)) on the
// scan paths of rendered scenes; the supervisor is the scene's own object classes or a person.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "attention/memory_file.h"
#include "attention/preference_modulator.h"
#include "attention/scan_path_training.h"
#include "cli/commands.h"
#include "cli/config_option.h"
#include "cli/validators.h"
#include "core/error.h"
#include "core/image_io.h"
#include "head/head_defaults.h"
#include "saliency/saliency_map_builder.h"
#include "saliency/scan_path_drawing.h"
#include "sim/egl_context.h"
#include "sim/ground_truth.h"
#include "sim/mujoco_head.h"
#include "sim/stereo_renderer.h"

namespace smart::cli {
namespace {

namespace fs = std::filesystem;

struct TrainArgs {
  std::vector<std::string> scenes, prefer, refuse;
  std::string memory, model = "icos-ica", filters, review_dir, config;
  bool interactive = false;
  int regions = 5, width = kDefaultImageWidth, height = kDefaultImageHeight;
  double vigilance = kPreferenceArtDefaults.vigilance;
};

const char* decisionName(Supervision s) {
  return s == Supervision::Prefer ? "prefer" : s == Supervision::Refuse ? "refuse" : "nothing";
}

// Asks at the terminal until the answer is y, n or skip; the region is drawn in png.
Supervision askPerson(const fs::path& png, const AttendedRegion& r, const std::string& scene) {
  for (;;) {
    std::cout << scene << " region " << r.rank << " at (" << std::lround(r.x) << ", "
              << std::lround(r.y) << "), shown in " << png.string()
              << ": prefer it? [y]es / [n]o, refuse it / [s]kip: " << std::flush;
    std::string answer;
    require(static_cast<bool>(std::getline(std::cin, answer)),
            "--interactive: standard input closed before an answer for region " +
                std::to_string(r.rank));
    if (answer == "y" || answer == "yes") return Supervision::Prefer;
    if (answer == "n" || answer == "no") return Supervision::Refuse;
    if (answer == "s" || answer == "skip") return Supervision::Ignore;
    std::cout << "please answer y, n or skip\n";
  }
}

void runTrain(const CLI::App& cmd, TrainArgs a) {
  require(a.interactive || !a.prefer.empty() || !a.refuse.empty(),
          "train: name a --prefer or --refuse class, or answer with --interactive");
  // The configuration's memory, saliency and camera keys where no flag says otherwise.
  SmartConfig config = loadConfigOption(a.config);
  resolveCameraFlags(cmd, config, a.width, a.height);
  resolveSaliencyFlags(cmd, config, a.model, a.filters);
  if (given(cmd, "--vigilance")) config.memory.art.vigilance = a.vigilance;
  const ClassSupervisor classes(a.prefer, a.refuse);
  // A new memory's fuzzy ART comes from the configuration; an existing one keeps its own.
  PreferenceMemory memory =
      loadOrCreatePreferenceMemory(a.memory, saliencyFeatureLayout(), config.memory.art);
  memory.setGainParams(config.memory.gain);
  const int preferred_before = memory.preferred().categoryCount();
  const int refused_before = memory.refused().categoryCount();

  const SaliencyParams& params = config.saliency;
  SaliencyMapBuilder builder(params);
  SaliencyMaps maps;
  sharedEglContext();  // one per process, never destroyed (see egl_context.h)
  StereoFrame frame;
  const fs::path review_dir = !a.review_dir.empty()
                                  ? fs::path(a.review_dir)
                                  : fs::path(a.memory).parent_path() / "train_review";
  int counts[3] = {0, 0, 0};  // by Supervision: Prefer, Refuse, Ignore
  for (const std::string& scene : a.scenes) {
    MujocoHead head(scene);
    StereoRenderer renderer(head, a.width, a.height);
    renderer.render(frame, kRenderColor | kRenderSegmentation);
    builder.compute(frame.left.color, maps);
    const std::string scene_name = fs::path(scene).stem().string();
    const auto supervise = [&](const AttendedRegion& r, const FeaturePatch&) {
      const std::string object_class = objectClassAt(frame.left, head, r.x, r.y);
      Supervision s = classes.decide(object_class);
      if (a.interactive) {
        const fs::path png =
            review_dir / (scene_name + "_region" + std::to_string(r.rank) + ".png");
        writePngAtomically(png, drawScanPath(frame.left.color, {r}));
        s = askPerson(png, r, scene_name);
      }
      std::cout << scene_name << " region " << r.rank << " (" << std::lround(r.x) << ", "
                << std::lround(r.y) << ") class \"" << object_class << "\": " << decisionName(s)
                << "\n";
      return s;
    };
    for (const SupervisedRegion& d :
         trainOnScanPath(maps, params.scan_path, a.regions, supervise, memory))
      ++counts[static_cast<int>(d.decision)];
  }
  savePreferenceMemory(a.memory, memory);
  std::cout << "trained " << a.memory << " on " << a.scenes.size() << " scene(s): " << counts[0]
            << " preferred, " << counts[1] << " refused, " << counts[2] << " left; categories "
            << memory.preferred().categoryCount() << " preferred (was " << preferred_before << "), "
            << memory.refused().categoryCount() << " refused (was " << refused_before << ")\n";
}

}  // namespace

void registerTrainCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "train", "Train the preference/refusal memory on the scan paths of rendered scenes");
  auto args = std::make_shared<TrainArgs>();
  cmd->add_option("--scene", args->scenes, "Scene MJCF file (repeat for more scenes)")->required();
  cmd->add_option("--prefer", args->prefer, "Object class to prefer (repeatable)");
  cmd->add_option("--refuse", args->refuse, "Object class to refuse (repeatable)");
  cmd->add_option("--memory", args->memory,
                  "Memory file: trained further when it exists, else created")
      ->required()
      ->check(outputFile());
  cmd->add_flag("--interactive", args->interactive,
                "Ask at the terminal (y/n/skip) for each region, shown in a PNG");
  cmd->add_option("--review-dir", args->review_dir,
                  "Folder for the --interactive PNGs (default: train_review beside the memory)");
  cmd->add_option("--regions", args->regions, "Scan-path regions per scene")
      ->check(CLI::Range(1, 100))
      ->default_val(5);
  cmd->add_option("--vigilance", args->vigilance, "Fuzzy ART vigilance rho of a new memory")
      ->check(CLI::Range(0.0, 1.0))
      ->default_val(kPreferenceArtDefaults.vigilance);
  cmd->add_option("--model", args->model, "Saliency integration model")
      ->check(CLI::IsMember({"ico", "icos", "icos-ica"}))
      ->default_val("icos-ica");
  cmd->add_option("--filters", args->filters, "ICA filter file (icos-ica)");
  cmd->add_option("--width", args->width, "Image width in pixels")->default_val(kDefaultImageWidth);
  cmd->add_option("--height", args->height, "Image height in pixels")
      ->default_val(kDefaultImageHeight);
  addConfigOption(*cmd, args->config);
  cmd->callback([cmd, args] { runTrain(*cmd, *args); });
}

}  // namespace smart::cli
