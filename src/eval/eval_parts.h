// Partial results of a sharded evaluation (`smart eval X --shard K/N`) and the checks `smart eval
// merge` makes before combining them: one envelope for every evaluation, figures kept beside it.
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "eval/eval_shard.h"

namespace smart {

// The file a part of evaluation `eval` writes into its out_dir: "<eval>-part-K-of-N.json".
std::string partFileName(std::string_view eval, const EvalShard& shard);

// A part's envelope: kind "smart eval <eval> part", format, shard, the work (what is divided and
// its seeds and options), the configuration and the code's identity; the evaluation adds its own
// results under keys of its own.
nlohmann::json partEnvelope(std::string_view eval, const EvalShard& shard, nlohmann::json work,
                            nlohmann::json config);

// Records a figure the part wrote beside its part file (name and content hash) for the merge.
void addPartFigure(nlohmann::json& part, const std::filesystem::path& figure_file);

struct EvalPart {
  std::filesystem::path file;
  EvalShard shard;
  nlohmann::json json;
};

// The part files among inputs: files as given, folders replaced by the *-part-K-of-N.json they
// hold (sorted). Throws SmartError naming a folder that holds none.
std::vector<std::filesystem::path> partFiles(const std::vector<std::filesystem::path>& inputs);

// Which evaluation a part file is of ("vergence", "table1", ...); throws naming the file.
std::string partEvaluation(const std::filesystem::path& file);

// The N parts of one work, sorted by index: each file a part of `eval` of the same N, with the
// same work, configuration, code and keys `shared` (the bars, the training), each part once and
// none missing. check(part) reads the part's own results; what it throws (SmartError, a JSON
// error) is reported as a malformed part naming the file. Every refusal is a SmartError naming
// the file and what is wrong; missing parts are listed as K/N for a rerun with --shard.
std::vector<EvalPart> readEvalParts(const std::vector<std::filesystem::path>& files,
                                    std::string_view eval, const std::vector<std::string>& shared,
                                    const std::function<void(const EvalPart&)>& check);

// The bytes of the figure `name` that the part holds (beside its file), checked to be the file
// the part recorded. Throws SmartError naming the figure otherwise.
std::string partFigure(const EvalPart& part, const std::string& name);

// Doubles travel exactly: JSON numbers in their shortest round-trip form, a value that is not
// finite (a depth nobody measured) as the string "nan", "inf" or "-inf".
nlohmann::json exactJson(double v);
double exactFromJson(const nlohmann::json& j);

}  // namespace smart
