#include "saliency/ica_filters.h"

#include <fmt/format.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/file_read.h"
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
  requireFiniteIn(f.response_scale, kMinIcaResponseScale, kMaxIcaResponseScale, where,
                  "filters.response_scale");
  for (Eigen::Index i = 0; i < f.unmixing.rows(); ++i) {
    for (Eigen::Index j = 0; j < f.unmixing.cols(); ++j)
      requireFiniteIn(f.unmixing(i, j), -kMaxIcaCoefficient, kMaxIcaCoefficient, where,
                      fmt::format("filters.unmixing[{}][{}]", i, j));
    // A filter of zeros responds to nothing: training on flat images makes them.
    require(f.unmixing.row(i).cwiseAbs().maxCoeff() > 0,
            fmt::format("{}: filters.unmixing[{}] is all zeros (a filter that responds to nothing; "
                        "were the training images flat?)",
                        where, i));
  }
  for (Eigen::Index j = 0; j < f.mean.size(); ++j)
    requireFiniteIn(f.mean(j), -kMaxIcaCoefficient, kMaxIcaCoefficient, where,
                    fmt::format("filters.mean[{}]", j));
}

// Numbers are read as double and checked before they become float: 1e39 is not silently inf.
std::vector<double> finiteNumbers(const nlohmann::json& array, const std::string& where,
                                  const std::string& field) {
  require(array.is_array(), where + ": " + field + " must be an array of numbers");
  std::vector<double> out;
  out.reserve(array.size());
  for (size_t j = 0; j < array.size(); ++j) {
    require(array[j].is_number(), fmt::format("{}: {}[{}] must be a number", where, field, j));
    out.push_back(requireFiniteIn(array[j].get<double>(), -kMaxIcaCoefficient, kMaxIcaCoefficient,
                                  where, fmt::format("{}[{}]", field, j)));
  }
  return out;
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
  const std::string text = readFileBytes(path, "ICA filter file", std::size_t{64} << 20);
  nlohmann::json file;
  try {
    file = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw SmartError(where + ": not an ICA filter file (invalid JSON at byte " +
                     std::to_string(e.byte) + ")");
  } catch (const nlohmann::json::exception& e) {  // a number too large for a double: 1e871
    throw SmartError(where + ": not an ICA filter file (" + e.what() + ")");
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
    const nlohmann::json& k = payload.at("patch_size");
    require(k.is_number_integer() && k.get<int64_t>() >= 1 && k.get<int64_t>() <= 31,
            where + ": filters.patch_size must be an odd integer 1..31, got " + k.dump());
    f.patch_size = k.get<int>();
    const nlohmann::json& scale = payload.at("response_scale");
    require(scale.is_number(), where + ": filters.response_scale must be a number");
    f.response_scale = scale.get<double>();
    f.trained_on = payload.at("trained_on").get<std::string>();
    const std::vector<double> mean = finiteNumbers(payload.at("mean"), where, "filters.mean");
    f.mean = Eigen::Map<const Eigen::VectorXd>(mean.data(), static_cast<Eigen::Index>(mean.size()))
                 .cast<float>();
    const nlohmann::json& rows = payload.at("unmixing");
    require(rows.is_array() && !rows.empty(), where + ": field \"unmixing\" is empty");
    for (size_t i = 0; i < rows.size(); ++i) {
      const std::vector<double> row =
          finiteNumbers(rows[i], where, fmt::format("filters.unmixing[{}]", i));
      if (i == 0)
        f.unmixing.resize(static_cast<Eigen::Index>(rows.size()),
                          static_cast<Eigen::Index>(row.size()));
      require(static_cast<Eigen::Index>(row.size()) == f.unmixing.cols(),
              where + ": unmixing rows differ in length");
      for (size_t j = 0; j < row.size(); ++j) f.unmixing(i, j) = static_cast<float>(row[j]);
    }
  } catch (const nlohmann::json::exception& e) {
    throw SmartError(where + ": bad field in \"filters\": " + e.what());
  }
  checkConsistent(f, where);
  return f;
}

std::string icaFilterChecksum(const std::string& payload_json) {
  return checksumOf(nlohmann::json::parse(payload_json));
}

std::filesystem::path defaultIcaFilterFile() {
  return projectDataDir() / "models" / "ica_filters_default.json";
}

}  // namespace smart
