// `smart ica-train`: learns the ICA filters of Eq. 1 from the conspicuity maps of training
// images (files, a folder, a list file) and/or of generated scenes rendered by the simulated
// head, and writes the versioned filter file.
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/config_option.h"
#include "cli/validators.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image_io.h"
#include "head/head_defaults.h"
#include "saliency/ica_training.h"
#include "saliency/saliency_map_builder.h"
#include "sim/egl_context.h"
#include "sim/mujoco_head.h"
#include "sim/scene_generator.h"
#include "sim/stereo_renderer.h"

namespace smart::cli {
namespace {

namespace fs = std::filesystem;

struct IcaTrainArgs {
  std::string images, out, config;
  int scenes = 0, width = kDefaultImageWidth, height = kDefaultImageHeight;
  bool figure_gate = false;  // SaliencyParams::symmetry_figure_gate
  IcaTrainingOptions training;
};

bool isImageFile(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".ppm" ||
         ext == ".pgm" || ext == ".tif" || ext == ".tiff";
}

// A folder (its image files, sorted), a .txt file (one path per line) or paths joined by commas.
std::vector<fs::path> listImages(const std::string& spec) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (fs::is_directory(spec, ec)) {
    for (const auto& entry : fs::directory_iterator(spec))
      if (entry.is_regular_file() && isImageFile(entry.path())) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    require(!files.empty(), spec + ": no image files (png, jpg, ...) in the folder");
  } else if (fs::path(spec).extension() == ".txt") {
    std::ifstream in(spec);
    require(in.good(), spec + ": image list not found or unreadable");
    for (std::string line; std::getline(in, line);)
      if (!line.empty() && line[0] != '#') files.emplace_back(line);
  } else {
    std::stringstream list(spec);
    for (std::string item; std::getline(list, item, ',');)
      if (!item.empty()) files.emplace_back(item);
  }
  return files;
}

void runIcaTrain(const CLI::App& cmd, IcaTrainArgs a) {
  require(!a.images.empty() || a.scenes > 0, "ica-train: give --images and/or --scenes N > 0");
  // The configuration's ica_training and saliency keys where no flag says otherwise.
  SmartConfig config = loadConfigOption(a.config);
  resolveCameraFlags(cmd, config, a.width, a.height);
  IcaTrainingOptions& t = config.ica_training;
  if (given(cmd, "--patch-size")) t.patch_size = a.training.patch_size;
  if (given(cmd, "--components")) t.components = a.training.components;
  if (given(cmd, "--patches-per-image")) t.patches_per_image = a.training.patches_per_image;
  if (given(cmd, "--seed")) t.seed = a.training.seed;
  if (given(cmd, "--figure-gate")) config.saliency.symmetry_figure_gate = a.figure_gate;
  t.trained_on = a.training.trained_on;
  a.training = t;
  a.figure_gate = config.saliency.symmetry_figure_gate;
  SaliencyParams params = config.saliency;
  params.model = SaliencyModel::Icos;  // the four maps I, O, S, C; no filters needed to train
  SaliencyMapBuilder builder(params);
  std::vector<SaliencyMaps> training;
  if (!a.images.empty()) {
    for (const fs::path& file : listImages(a.images)) {
      SaliencyMaps maps;
      builder.compute(readColorImage(file, kMinSaliencyImageSide, kMaxSaliencyImagePixels), maps);
      maps.image = cv::Mat();  // only the maps are needed; free the pixels
      training.push_back(std::move(maps));
    }
  }
  if (a.scenes > 0) {
    const fs::path folder =
        fs::temp_directory_path() / ("smart-ica-train-" + std::to_string(::getpid()));
    fs::create_directories(folder);
    sharedEglContext();  // one per process, never destroyed (see egl_context.h)
    for (int seed = 1; seed <= a.scenes; ++seed) {
      SceneGeneratorOptions scene;
      scene.seed = static_cast<uint64_t>(seed);
      scene.objects = 12;
      const fs::path scene_file = folder / ("scene_" + std::to_string(seed) + ".xml");
      scene.head_include = headIncludePathFor(scene_file, headModelFile());
      writeTextAtomically(scene_file, generateScene(scene));
      MujocoHead head(scene_file);
      StereoRenderer renderer(head, a.width, a.height);
      StereoFrame frame;
      renderer.render(frame, kRenderColor);
      for (const EyeImage* eye : {&frame.left, &frame.right}) {
        SaliencyMaps maps;
        builder.compute(eye->color, maps);
        maps.image = cv::Mat();
        training.push_back(std::move(maps));
      }
    }
    fs::remove_all(folder);
  }
  if (a.training.trained_on.empty()) {
    std::ostringstream what;
    what << "smart ica-train";
    if (!a.images.empty()) what << " --images " << a.images;
    if (a.scenes > 0)
      what << " --scenes " << a.scenes << " (" << a.width << "x" << a.height << ", both eyes)";
    what << " --patch-size " << a.training.patch_size << " --components " << a.training.components
         << " --patches-per-image " << a.training.patches_per_image << " --seed "
         << a.training.seed;
    if (a.figure_gate) what << " --figure-gate";
    a.training.trained_on = what.str();
  }
  FastIcaResult diagnostics;
  const IcaFilters filters = trainIcaFilters(training, a.training, &diagnostics);
  writeIcaFilters(a.out, filters);
  std::cout << "wrote " << a.out << ": " << filters.components() << " filters of 4x"
            << filters.patch_size << "x" << filters.patch_size << " from " << training.size()
            << " images, FastICA " << (diagnostics.converged ? "converged" : "did NOT converge")
            << " in " << diagnostics.iterations << " iterations\n";
}

}  // namespace

void registerIcaTrainCommand(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("ica-train", "Learn the ICA filters of the icos-ica saliency model");
  auto args = std::make_shared<IcaTrainArgs>();
  cmd->add_option("--images", args->images, "Training images: a folder, a .txt list or a,b,c");
  cmd->add_option("--scenes", args->scenes,
                  "Also render N generated scenes (seeds 1..N), both eyes")
      ->check(CLI::Range(0, 10000))
      ->default_val(0);
  cmd->add_option("--width", args->width, "Rendered image width")->default_val(kDefaultImageWidth);
  cmd->add_option("--height", args->height, "Rendered image height")
      ->default_val(kDefaultImageHeight);
  cmd->add_option("--patch-size", args->training.patch_size, "Filter side in map pixels (odd)")
      ->check(CLI::Range(1, 31))
      ->default_val(5);
  cmd->add_option("--components", args->training.components, "Number of ICA filters")
      ->check(CLI::Range(1, 1000))
      ->default_val(12);
  cmd->add_option("--patches-per-image", args->training.patches_per_image,
                  "Random patches per image")
      ->check(CLI::Range(1, 1000000))
      ->default_val(400);
  cmd->add_option("--seed", args->training.seed, "Patch sampling and FastICA seed")->default_val(1);
  cmd->add_flag("--figure-gate", args->figure_gate,
                "Learn on symmetry maps gated by figure and ground (not in the paper)");
  cmd->add_option("--out", args->out, "Output filter file (JSON)")->required()->check(outputFile());
  addConfigOption(*cmd, args->config);
  cmd->callback([cmd, args] { runIcaTrain(*cmd, *args); });
}

}  // namespace smart::cli
