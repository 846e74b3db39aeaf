#include "eval/eval_parts.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>

#include "core/code_identity.h"
#include "core/error.h"
#include "core/file_read.h"

namespace smart {
namespace {

namespace fs = std::filesystem;

constexpr int kPartFormat = 1;
constexpr std::string_view kKindPrefix = "smart eval ", kKindSuffix = " part";

std::string kindOf(std::string_view eval) {
  return fmt::format("{}{}{}", kKindPrefix, eval, kKindSuffix);
}

// "<eval>-part-K-of-N.json"
const std::regex& partNamePattern() {
  static const std::regex pattern(R"(([a-z0-9]+)-part-[0-9]+-of-[0-9]+\.json)");
  return pattern;
}

nlohmann::json parsePart(const fs::path& file) {
  const std::string bytes = readFileBytes(file, "partial result (smart eval ... --shard)");
  try {
    return nlohmann::json::parse(bytes);
  } catch (const nlohmann::json::exception& e) {
    throw SmartError(file.string() + ": malformed partial result: " + e.what());
  }
}

std::string evaluationOf(const fs::path& file, const nlohmann::json& j) {
  const std::string kind = j.is_object() && j.contains("kind") && j["kind"].is_string()
                               ? j["kind"].get<std::string>()
                               : "";
  if (!kind.starts_with(kKindPrefix) || !kind.ends_with(kKindSuffix) ||
      kind.size() <= kKindPrefix.size() + kKindSuffix.size())
    throw SmartError(file.string() +
                     ": not a partial result of smart eval (its \"kind\" must be \"smart eval "
                     "<evaluation> part\")");
  return kind.substr(kKindPrefix.size(), kind.size() - kKindPrefix.size() - kKindSuffix.size());
}

// The first place two JSON values differ, as a JSON pointer ("/work/seed").
std::string firstDifference(const nlohmann::json& a, const nlohmann::json& b) {
  const nlohmann::json patch = nlohmann::json::diff(a, b);
  return patch.empty() ? "" : patch.at(0).at("path").get<std::string>();
}

// What a difference at a JSON pointer means for people.
std::string differenceName(const std::string& at) {
  if (at.starts_with("/code")) return "build of smart";
  if (at.starts_with("/config")) return "configuration";
  if (at.starts_with("/work")) return "work";
  const size_t end = at.find('/', 1);
  return at.substr(1, end == std::string::npos ? std::string::npos : end - 1);
}

}  // namespace

std::string partFileName(std::string_view eval, const EvalShard& shard) {
  return fmt::format("{}-part-{}-of-{}.json", eval, shard.index, shard.count);
}

nlohmann::json partEnvelope(std::string_view eval, const EvalShard& shard, nlohmann::json work,
                            nlohmann::json config) {
  return {{"kind", kindOf(eval)},
          {"format", kPartFormat},
          {"shard", {{"index", shard.index}, {"count", shard.count}}},
          {"work", std::move(work)},
          {"config", std::move(config)},
          {"code", codeIdentity()},
          {"figures", nlohmann::json::object()}};
}

void addPartFigure(nlohmann::json& part, const fs::path& figure_file) {
  part["figures"][figure_file.filename().string()] =
      contentHash(readFileBytes(figure_file, "figure"));
}

std::vector<fs::path> partFiles(const std::vector<fs::path>& inputs) {
  std::vector<fs::path> files;
  for (const fs::path& in : inputs) {
    std::error_code ec;
    if (!fs::is_directory(in, ec)) {
      files.push_back(in);
      continue;
    }
    std::vector<fs::path> found;
    for (const auto& entry : fs::directory_iterator(in))
      if (std::regex_match(entry.path().filename().string(), partNamePattern()))
        found.push_back(entry);
    if (found.empty())
      throw SmartError(in.string() + ": no partial result (*-part-K-of-N.json) in this folder");
    std::sort(found.begin(), found.end());
    files.insert(files.end(), found.begin(), found.end());
  }
  require(!files.empty(), "eval merge: no partial results given");
  return files;
}

std::string partEvaluation(const fs::path& file) { return evaluationOf(file, parsePart(file)); }

std::vector<EvalPart> readEvalParts(const std::vector<fs::path>& files, std::string_view eval,
                                    const std::vector<std::string>& shared,
                                    const std::function<void(const EvalPart&)>& check) {
  require(!files.empty(), "eval merge: no partial results given");
  std::vector<EvalPart> parts;
  std::vector<std::string> keys = {"work", "config"};
  keys.insert(keys.end(), shared.begin(), shared.end());
  keys.push_back("code");
  std::vector<nlohmann::json> common;  // per part, the values of keys
  for (const fs::path& file : files) {
    EvalPart part{file, {}, parsePart(file)};
    const nlohmann::json& j = part.json;
    const std::string of = evaluationOf(file, j);
    if (of != eval)
      throw SmartError(fmt::format("{}: a part of smart eval {}, not of smart eval {}",
                                   file.string(), of, eval));
    try {
      if (j.at("format").get<int>() != kPartFormat)
        throw SmartError(fmt::format("format {} (this code reads format {})", j.at("format").dump(),
                                     kPartFormat));
      part.shard.index = j.at("shard").at("index").get<int>();
      part.shard.count = j.at("shard").at("count").get<int>();
      if (part.shard.count < 1 || part.shard.index < 0 || part.shard.index >= part.shard.count)
        throw SmartError("shard " + j.at("shard").dump() + " is not a part K/N with 0 <= K < N");
      // What every part must share, in the order a difference is reported: the work first.
      nlohmann::json c = nlohmann::json::array();
      for (const std::string& key : keys) c.push_back(j.at(key));
      for (const auto& [name, hash] : j.at("figures").items()) hash.get<std::string>();
      check(part);
      common.push_back(std::move(c));
    } catch (const nlohmann::json::exception& e) {
      throw SmartError(file.string() + ": malformed partial result: " + e.what());
    } catch (const SmartError& e) {
      throw SmartError(file.string() + ": " + e.what());
    }
    parts.push_back(std::move(part));
  }
  const EvalPart& first = parts.front();
  const int n = first.shard.count;
  std::map<int, size_t> by_index;
  for (size_t i = 0; i < parts.size(); ++i) {
    const EvalPart& p = parts[i];
    if (p.shard.count != n)
      throw SmartError(fmt::format("{}: part {} of another split than {} (part {})",
                                   p.file.string(), p.shard.label(), first.file.string(),
                                   first.shard.label()));
    if (common[i] != common[0]) {
      size_t key = 0;
      while (common[i][key] == common[0][key]) ++key;
      const std::string at = "/" + keys[key] + firstDifference(common[0][key], common[i][key]);
      throw SmartError(fmt::format("{}: another {} than {} (first difference at {})",
                                   p.file.string(), differenceName(at), first.file.string(), at));
    }
    const auto [it, added] = by_index.emplace(p.shard.index, i);
    if (!added)
      throw SmartError(fmt::format("{}: part {} is given twice (also {})", p.file.string(),
                                   p.shard.label(), parts[it->second].file.string()));
  }
  std::vector<std::string> missing;
  for (int k = 0; k < n; ++k)
    if (!by_index.count(k)) missing.push_back(EvalShard{k, n}.label());
  if (!missing.empty())
    throw SmartError(fmt::format("eval merge: {} of {} parts missing: {} (rerun them with --shard)",
                                 missing.size(), n, fmt::join(missing, ", ")));
  std::sort(parts.begin(), parts.end(),
            [](const EvalPart& a, const EvalPart& b) { return a.shard.index < b.shard.index; });
  return parts;
}

std::string partFigure(const EvalPart& part, const std::string& name) {
  const nlohmann::json& figures = part.json.at("figures");
  if (!figures.contains(name))
    throw SmartError(fmt::format("{}: part {} holds no figure {}", part.file.string(),
                                 part.shard.label(), name));
  const fs::path file = part.file.parent_path() / name;
  const std::string bytes = readFileBytes(file, "figure of a partial result");
  if (contentHash(bytes) != figures.at(name).get<std::string>())
    throw SmartError(fmt::format("{}: not the figure part {} wrote ({} recorded in {})",
                                 file.string(), part.shard.label(),
                                 figures.at(name).get<std::string>(), part.file.string()));
  return bytes;
}

nlohmann::json exactJson(double v) {
  if (std::isfinite(v)) return v;
  return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
}

double exactFromJson(const nlohmann::json& j) {
  if (j.is_number()) return j.get<double>();
  const std::string s = j.get<std::string>();
  if (s == "nan") return NAN;
  if (s == "inf") return INFINITY;
  if (s == "-inf") return -INFINITY;
  throw SmartError("'" + s + "' is not a number");
}

}  // namespace smart
