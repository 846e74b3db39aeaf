#include "saliency/ica_filters.h"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image_io.h"

namespace smart {
namespace {

constexpr const char* kFormat = "smart-ica-filters";

// FNV-1a 64 of the payload's canonical JSON text: catches edits and truncation of the numbers.
std::string checksumOf(const nlohmann::json& payload) {
  uint64_t hash = 1469598103934665603ull;
  for (unsigned char c : payload.dump()) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

nlohmann::json payloadOf(const IcaFilters& f) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < f.components(); ++i) {
    std::vector<float> row(f.unmixing.cols());
    for (int j = 0; j < f.unmixing.cols(); ++j) row[j] = f.unmixing(i, j);
    rows.push_back(row);
  }
  std::vector<float> mean(f.mean.data(), f.mean.data() + f.mean.size());
  return {{"patch_size", f.patch_size},
          {"channels", {"I", "O", "S", "C"}},
          {"components", f.components()},
          {"response_scale", f.response_scale},
          {"trained_on", f.trained_on},
          {"mean", mean},
          {"unmixing", rows}};
}

void checkConsistent(const IcaFilters& f, const std::string& where) {
  require(f.patch_size >= 1 && f.patch_size % 2 == 1 && f.patch_size <= 31,
          where + ": patch_size must be odd, 1..31, got " + std::to_string(f.patch_size));
  require(f.components() >= 1 && f.unmixing.cols() == f.patchDimension(),
          where + ": unmixing must be components x " + std::to_string(f.patchDimension()));
  require(f.mean.size() == f.patchDimension(),
          where + ": mean must have " + std::to_string(f.patchDimension()) + " values");
  require(f.response_scale > 0, where + ": response_scale must be > 0");
}

}  // namespace

void writeIcaFilters(const std::filesystem::path& path, const IcaFilters& filters) {
  checkConsistent(filters, path.string());
  const nlohmann::json payload = payloadOf(filters);
  const nlohmann::json file = {{"format", kFormat},
                               {"version", kIcaFilterFileVersion},
                               {"checksum_fnv1a64", checksumOf(payload)},
                               {"filters", payload}};
  writeTextAtomically(path, file.dump(1) + "\n");
}

IcaFilters readIcaFilters(const std::filesystem::path& path) {
  const std::string where = path.string();
  std::ifstream in(path, std::ios::binary);
  require(in.good(), where + ": ICA filter file not found or unreadable");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json file;
  try {
    file = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error& e) {
    throw SmartError(where + ": not an ICA filter file (invalid JSON at byte " +
                     std::to_string(e.byte) + ")");
  }
  require(file.is_object() && file.value("format", "") == kFormat,
          where + ": field \"format\" must be \"" + kFormat + "\"");
  require(file.contains("version") && file["version"].is_number_integer(),
          where + ": field \"version\" missing");
  const int version = file["version"].get<int>();
  require(version == kIcaFilterFileVersion,
          where + ": filter file version " + std::to_string(version) + ", this build reads " +
              std::to_string(kIcaFilterFileVersion) + " (retrain with smart ica-train)");
  require(file.contains("filters") && file["filters"].is_object(),
          where + ": field \"filters\" missing");
  const nlohmann::json& payload = file["filters"];
  require(file.value("checksum_fnv1a64", "") == checksumOf(payload),
          where + ": checksum mismatch (file corrupt or edited)");
  IcaFilters f;
  try {
    f.patch_size = payload.at("patch_size").get<int>();
    f.response_scale = payload.at("response_scale").get<double>();
    f.trained_on = payload.at("trained_on").get<std::string>();
    const auto mean = payload.at("mean").get<std::vector<float>>();
    f.mean = Eigen::Map<const Eigen::VectorXf>(mean.data(), static_cast<Eigen::Index>(mean.size()));
    const auto rows = payload.at("unmixing").get<std::vector<std::vector<float>>>();
    require(!rows.empty(), where + ": field \"unmixing\" is empty");
    f.unmixing.resize(static_cast<Eigen::Index>(rows.size()),
                      static_cast<Eigen::Index>(rows[0].size()));
    for (size_t i = 0; i < rows.size(); ++i) {
      require(rows[i].size() == rows[0].size(), where + ": unmixing rows differ in length");
      for (size_t j = 0; j < rows[i].size(); ++j) f.unmixing(i, j) = rows[i][j];
    }
  } catch (const nlohmann::json::exception& e) {
    throw SmartError(where + ": bad field in \"filters\": " + e.what());
  }
  checkConsistent(f, where);
  return f;
}

std::filesystem::path defaultIcaFilterFile() {
  return projectDataDir() / "models" / "ica_filters_default.json";
}

}  // namespace smart
