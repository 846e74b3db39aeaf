// Partial results of `smart eval vergence --shard K/N` and their exact merge (`smart eval
// merge`): every scene's fixations and loop summary in full, so that the merge writes what one
// process over the whole work would have written (all numbers but wall times).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "eval/vergence_eval.h"

namespace smart {

// The part file's content: which part of how many, the work (every scene's name, the seeds and
// options), the configuration, the bars, the code's identity, and the part's own runs.
nlohmann::json vergencePartJson(const VergenceEvalOptions& options,
                                const std::vector<std::string>& scene_names,
                                const std::vector<VergenceSceneRun>& runs,
                                const VergenceBars& bars);

// Reads the parts (files, or folders holding vergence-part-*.json), checks that they are the N
// parts of one work made by this code with one configuration, each once, and writes summary.json,
// results.md and the plots into out_dir as evaluateVergence over the whole work would. Throws
// SmartError naming the file and what is wrong: unreadable or malformed, another work,
// configuration, code or N, a part given twice, the parts that are missing.
VergenceEvalResult mergeVergenceParts(const std::vector<std::filesystem::path>& parts,
                                      const std::filesystem::path& out_dir, bool plots = true);

}  // namespace smart
