// SmartConfig: every stage's parameters in one value, read from a JSON configuration file
// (`--config FILE`) and written back with every default and a one-line meaning per key.
// In: a file (JSON, // comments allowed). Out: the parameter structs the stages take.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "attention/fuzzy_art.h"
#include "attention/preference_memory.h"
#include "camera/camera_model.h"
#include "controllers/vergence_params.h"
#include "head/head_defaults.h"
#include "saliency/ica_training.h"
#include "saliency/saliency_params.h"

namespace smart {

// The images the cameras deliver (simulated eyes render at this size).
struct CameraParams {
  int width = kDefaultImageWidth;
  int height = kDefaultImageHeight;
  CameraModelParams model;  // the simulated eyes' imperfections; ideal by default
};

// The head's geometry where it is not read from the model.
struct HeadParams {
  double baseline_m = kDefaultBaselineM;  // between the optical centres at zero eye pan
};

// The preference/refusal memory (paper section 2.3): fuzzy ART of a new memory, and its gains.
struct MemoryParams {
  FuzzyArtParams art = kPreferenceArtDefaults;
  PreferenceGainParams gain;
};

struct SmartConfig {
  CameraParams camera;
  HeadParams head;
  SaliencyParams saliency;
  IcaTrainingOptions ica_training;
  MemoryParams memory;
  VergenceParams vergence;
};

// The configuration in path: every key optional (missing keys keep their defaults). Throws
// SmartError with one line naming the file, the key and what was expected for an unknown key, a
// value of the wrong type or out of range, or a file that is not JSON.
SmartConfig loadConfig(const std::filesystem::path& path);
// The same from a JSON value; `source` names it in errors.
SmartConfig configFromJson(const nlohmann::json& j, const std::string& source);
// The same over the values of start instead of the defaults.
SmartConfig configFromJson(const nlohmann::json& j, const std::string& source,
                           const SmartConfig& start);
// A camera model: a preset's name (ideal, typical, harsh) or a JSON file of camera.model's keys
// (missing keys keep ideal's values). Throws SmartError naming the file and key, or listing
// the presets.
CameraModelParams loadCameraModel(const std::string& preset_or_file);

// A JSON file (// comments allowed) of at most 16 MiB; `what` names it in errors ("grid"): a
// missing file or bad JSON throws SmartError naming the path and the byte.
nlohmann::json readJsonFile(const std::filesystem::path& path, const char* what);

// Every key with its value: what eval outputs record, and what loadConfig reads back.
nlohmann::json configJson(const SmartConfig& config);
// The same as text for people: JSON with a // comment per key saying what it is and its range.
std::string describeConfig(const SmartConfig& config);

}  // namespace smart
