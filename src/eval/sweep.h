// Parameter sweeps (`smart sweep --grid FILE`): a grid of configurations (issue 9's files,
// config keys set to values, camera presets, seeds) expanded into work items with stable ids,
// and the items' results gathered into one table (Markdown, CSV) and a plot, a row per
// configuration (its seeds averaged).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "eval/eval_shard.h"

namespace smart {

// One evaluation run of the sweep.
struct SweepItem {
  std::string id;             // from its settings alone: the same item keeps its id in any grid
  std::string configuration;  // the id of its row: its settings but the seed
  // {"config": file or "", "camera": preset or "", "set": {key: value}, "seed": n or null}
  nlohmann::json settings;
  nlohmann::json config;           // the full configuration it runs with (configJson)
  std::vector<std::string> flags;  // --camera C, --seed S when the grid sets them
};

struct SweepGrid {
  std::filesystem::path file;
  std::string eval;                    // vergence, table1, table2, popout
  std::vector<std::string> eval_args;  // the evaluation's options every item runs with
  std::vector<std::string> columns;    // JSON pointers into the evaluation's result file
  std::vector<SweepItem> items;        // configuration, camera, set values, seed (innermost)
  // The work as parts record it: eval, its options, columns, every item's id and settings.
  nlohmann::json work() const;
};

// Reads and expands a grid file (JSON, // comments allowed):
//   {"eval": ["vergence", "--scenes", "20"],
//    "grid": {"config": ["a.json", ""], "camera": ["ideal", "typical"],
//             "set": {"vergence.landmark.tau_m": [0.3, 0.5]}, "seed": [1, 2]},
//    "columns": ["/cards/vergence_error_median_deg"]}
// Every key but "eval" is optional; config files are relative to the grid file ("" = defaults).
// Throws SmartError naming the file and the key, item or value that is wrong.
SweepGrid readSweepGrid(const std::filesystem::path& file);

// The file each evaluation writes its result to (summary.json, table1.json, ...).
std::string sweepResultFile(const std::string& eval);

// One item's results: the value of each column (NaN when its result lacks it or it is null).
struct SweepRow {
  std::string id;
  std::vector<double> values;
};

// The row of an item from its result file in item_dir. Throws SmartError naming the file.
SweepRow sweepRow(const SweepGrid& grid, const SweepItem& item,
                  const std::filesystem::path& item_dir);

// sweep.md, sweep.csv (a row per configuration: mean, min and max over its seeds),
// sweep_items.csv (a row per item) and sweep.png (the first column per configuration, seeds'
// range as error bars) into out_dir, all or nothing. rows: one per item of the grid, any order.
// Returns the Markdown table.
std::string writeSweepTable(const nlohmann::json& work, const std::vector<SweepRow>& rows,
                            const std::filesystem::path& out_dir);

// The part file of `smart sweep --shard K/N`: the work (grid.work()) and the rows of its items,
// exact.
nlohmann::json sweepPartJson(const SweepGrid& grid, const EvalShard& shard,
                             const std::vector<SweepRow>& rows);

// `smart eval merge` of sweep parts (files, as partFiles gives them): every item's row into the
// tables and plot one process over the whole grid writes. Returns the Markdown table.
std::string mergeSweepParts(const std::vector<std::filesystem::path>& parts,
                            const std::filesystem::path& out_dir);

}  // namespace smart
