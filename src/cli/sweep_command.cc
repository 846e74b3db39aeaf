// `smart sweep --grid FILE --out DIR`: a grid of configurations, camera presets and seeds run as
// `smart eval` items (child processes, --jobs at a time; items done before are kept), gathered
// into DIR/sweep.md, sweep.csv, sweep_items.csv and sweep.png. --shard K/N runs every N-th item
// and writes a part for `smart eval merge`; --list prints the items.
#include <fmt/format.h>

#include <cstdio>
#include <fstream>
#include <iostream>

#include "cli/commands.h"
#include "cli/local_parts.h"
#include "cli/validators.h"
#include "core/atomic_file.h"
#include "core/code_identity.h"
#include "core/error.h"
#include "eval/eval_outputs.h"
#include "eval/eval_parts.h"
#include "eval/sweep.h"

namespace smart::cli {
namespace {

namespace fs = std::filesystem;

// What an item ran, written when it has run well: an item whose record matches is not run again.
nlohmann::json itemRecord(const SweepItem& item, const std::vector<std::string>& args) {
  return {{"id", item.id}, {"settings", item.settings}, {"args", args}, {"code", codeIdentity()}};
}

bool doneBefore(const fs::path& dir, const nlohmann::json& record, const std::string& result) {
  std::error_code ec;
  if (!fs::is_regular_file(dir / "item.json", ec) || !fs::is_regular_file(dir / result, ec))
    return false;
  try {
    return nlohmann::json::parse(std::ifstream(dir / "item.json")) == record;
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

}  // namespace

void registerSweepCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "sweep", "Run a grid of configurations, cameras and seeds and tabulate the results");
  auto grid_file = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto shard = std::make_shared<std::string>("0/1");
  auto jobs = std::make_shared<int>(1);
  auto list = std::make_shared<bool>(false);
  cmd->add_option("--grid", *grid_file, "Grid file (JSON; docs/SWEEPS.md)")->required();
  cmd->add_option("--out", *out, "Output folder: items/ID per item, " + evalOutputList("sweep"))
      ->check(outputFolder());
  cmd->add_option("--shard", *shard,
                  "Run only part K of N of the items (K/N): --out gets sweep-part-K-of-N.json "
                  "for smart eval merge")
      ->default_val("0/1");
  cmd->add_option("--jobs", *jobs, "Items run at a time (each a smart eval process)")
      ->default_val(1)
      ->check(CLI::Range(1, 64));
  cmd->add_flag("--list", *list, "Print the items (id, row, command) and stop");
  cmd->callback([grid_file, out, shard, jobs, list] {
    const SweepGrid grid = readSweepGrid(*grid_file);
    const EvalShard part = parseShard(*shard);
    auto argsOf = [&](const SweepItem& item, const fs::path& dir) {
      std::vector<std::string> args = {"smart", "eval", grid.eval};
      args.insert(args.end(), grid.eval_args.begin(), grid.eval_args.end());
      args.insert(args.end(), {"--config", (dir / "config.json").string()});
      args.insert(args.end(), item.flags.begin(), item.flags.end());
      args.insert(args.end(), {"--out", dir.string()});
      return args;
    };
    if (*list) {
      for (size_t i = 0; i < grid.items.size(); ++i) {
        if (!part.owns(static_cast<int>(i))) continue;
        const SweepItem& item = grid.items[i];
        std::string command;
        for (const std::string& a : argsOf(item, fs::path("OUT/items") / item.id))
          command += (command.empty() ? "" : " ") + a;
        std::cout << item.id << "\t" << item.configuration << "\t" << command << "\n";
      }
      return;
    }
    if (out->empty()) throw SmartError("sweep: --out is required (or --list)");
    const fs::path items_dir = fs::path(*out) / "items";
    const std::string result = sweepResultFile(grid.eval);
    std::vector<ChildRun> runs;
    std::vector<const SweepItem*> owned;
    std::vector<nlohmann::json> records;
    for (size_t i = 0; i < grid.items.size(); ++i) {
      if (!part.owns(static_cast<int>(i))) continue;
      const SweepItem& item = grid.items[i];
      owned.push_back(&item);
      const fs::path dir = items_dir / item.id;
      const std::vector<std::string> args = argsOf(item, dir);
      const nlohmann::json record = itemRecord(item, args);
      if (doneBefore(dir, record, result)) {
        std::fprintf(stderr, "sweep: %s done before, kept\n", item.id.c_str());
        continue;
      }
      fs::create_directories(dir);
      fs::remove(dir / "item.json");
      writeTextAtomically(dir / "config.json", item.config.dump(2) + "\n");
      runs.push_back({args, dir / "log.txt", item.id});
      records.push_back(record);
    }
    std::fprintf(stderr, "sweep: %zu items (%zu to run, %d at a time)\n", owned.size(), runs.size(),
                 *jobs);
    const std::vector<ChildFailure> failed = runChildren(runs, *jobs, "items");
    std::vector<bool> ran_well(runs.size(), true);
    for (const ChildFailure& f : failed) ran_well[f.index] = false;
    for (size_t r = 0; r < runs.size(); ++r)
      if (ran_well[r])
        writeTextAtomically(runs[r].log.parent_path() / "item.json", records[r].dump(2) + "\n");
    if (!failed.empty())
      throw SmartError(fmt::format("sweep: {} of {} items failed, logs in {}/ID/log.txt: {}",
                                   failed.size(), owned.size(), items_dir.string(),
                                   describeFailures(runs, failed)));
    std::vector<SweepRow> rows;
    for (const SweepItem* item : owned) rows.push_back(sweepRow(grid, *item, items_dir / item->id));
    if (!part.whole()) {
      writeTextAtomically(fs::path(*out) / partFileName("sweep", part),
                          sweepPartJson(grid, part, rows).dump() + "\n");
      std::fprintf(stderr, "part %s: wrote %s/%s; combine the %d parts with smart eval merge\n",
                   part.label().c_str(), out->c_str(), partFileName("sweep", part).c_str(),
                   part.count);
      return;
    }
    std::cout << writeSweepTable(grid.work(), rows, *out);
    std::cout << "\nwrote " << *out << "/" << evalOutputList("sweep") << "\n";
  });
}

}  // namespace smart::cli
