// `smart saliency`: the bottom-up static saliency map and scan path of one image, as one JSON
// object on stdout; with --out also saliency.png, scanpath.png and the maps I, C, O, S.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "attention/memory_file.h"
#include "attention/preference_modulator.h"
#include "cli/commands.h"
#include "cli/config_option.h"
#include "cli/json_numbers.h"
#include "cli/validators.h"
#include "core/error.h"
#include "core/image_io.h"
#include "saliency/saliency_map_builder.h"
#include "saliency/scan_path.h"
#include "saliency/scan_path_drawing.h"

namespace smart::cli {
namespace {

struct SaliencyArgs {
  std::string image, model = "icos-ica", filters, out, config;
  int regions = 5, repeat = 1;
  // --memory FILE (top-down attention stage): its option goes here, and the RegionModulator it
  // builds is passed to computeScanPath in runSaliency (modulator below).
  std::string memory;
};

// Rounded to 1/per units so the JSON shows short numbers (228.68, not 228.68000000000001).

void runSaliency(const CLI::App& cmd, const SaliencyArgs& a) {
  SmartConfig config = loadConfigOption(a.config);
  resolveSaliencyFlags(cmd, config, a.model, a.filters);
  const SaliencyParams& params = config.saliency;
  const cv::Mat image = readColorImage(a.image, kMinSaliencyImageSide, kMaxSaliencyImagePixels);
  SaliencyMapBuilder builder(params);
  SaliencyMaps maps;
  std::vector<double> ms;
  for (int k = 0; k < a.repeat; ++k) {
    const auto start = std::chrono::steady_clock::now();
    builder.compute(image, maps);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                     .count());
  }
  std::sort(ms.begin(), ms.end());
  const double median =
      ms.size() % 2 ? ms[ms.size() / 2] : 0.5 * (ms[ms.size() / 2 - 1] + ms[ms.size() / 2]);

  RegionModulator* modulator = nullptr;  // the top-down memory (--memory), when given
  std::unique_ptr<PreferenceMemory> memory;
  std::unique_ptr<PreferenceModulator> preference;
  if (!a.memory.empty()) {
    memory =
        std::make_unique<PreferenceMemory>(loadPreferenceMemory(a.memory, saliencyFeatureLayout()));
    memory->setGainParams(config.memory.gain);
    preference = std::make_unique<PreferenceModulator>(*memory);
    modulator = preference.get();
  }
  const std::vector<AttendedRegion> regions =
      computeScanPath(maps, a.regions, params.scan_path, modulator);

  nlohmann::ordered_json regions_json = nlohmann::ordered_json::array();
  for (const AttendedRegion& r : regions)
    regions_json.push_back({{"rank", r.rank},
                            {"x", rounded(r.x, 100)},
                            {"y", rounded(r.y, 100)},
                            {"radius", rounded(r.radius, 100)},
                            {"saliency", rounded(r.saliency, 1e5)}});
  const nlohmann::ordered_json result = {{"width", image.cols},
                                         {"height", image.rows},
                                         {"model", saliencyModelName(params.model)},
                                         {"ms_median", rounded(median, 1000)},
                                         {"regions", regions_json}};
  if (!a.out.empty()) {
    const std::filesystem::path out(a.out);
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    require(!ec, out.string() + ": cannot create the output folder (" + ec.message() + ")");
    writePngAtomically(out / "saliency.png", mapToImage8(maps.saliency, image.size()));
    writePngAtomically(out / "scanpath.png", drawScanPath(image, regions));
    writePngAtomically(out / "I.png", mapToImage8(maps.intensity, image.size()));
    writePngAtomically(out / "C.png", mapToImage8(maps.color, image.size()));
    writePngAtomically(out / "O.png", mapToImage8(maps.orientation, image.size()));
    writePngAtomically(out / "S.png", mapToImage8(maps.symmetry, image.size()));
  }
  std::cout << result.dump() << "\n";
}

}  // namespace

void registerSaliencyCommand(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("saliency", "Bottom-up static saliency map and scan path of an image");
  auto args = std::make_shared<SaliencyArgs>();
  cmd->add_option("image", args->image, "Input image (PNG, JPEG, ...)")->required();
  cmd->add_option("--model", args->model, "Integration model")
      ->check(CLI::IsMember({"ico", "icos", "icos-ica"}))
      ->default_val("icos-ica");
  cmd->add_option("--filters", args->filters,
                  "ICA filter file (icos-ica); default models/ica_filters_default.json");
  cmd->add_option("--regions", args->regions, "Number of scan-path regions")
      ->check(CLI::Range(0, 1000))
      ->default_val(5);
  cmd->add_option("--repeat", args->repeat, "Repeat the map computation K times (ms_median)")
      ->check(CLI::Range(1, 100000))
      ->default_val(1);
  cmd->add_option("--memory", args->memory,
                  "Preference/refusal memory (smart train) that modulates the scan path");
  cmd->add_option("--out", args->out,
                  "Folder for saliency.png scanpath.png I.png C.png O.png S.png")
      ->check(outputFolder());
  addConfigOption(*cmd, args->config);
  cmd->callback([cmd, args] { runSaliency(*cmd, *args); });
}

}  // namespace smart::cli
