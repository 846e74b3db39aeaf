#include "eval/sweep.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "config/smart_config.h"
#include "core/atomic_file.h"
#include "core/code_identity.h"
#include "core/error.h"
#include "core/file_read.h"
#include "eval/eval_outputs.h"
#include "eval/eval_parts.h"
#include "eval/gnuplot.h"
#include "eval/popout_eval.h"

namespace smart {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr size_t kMaxItems = 10000;
const std::vector<std::string> kEvals = {"vergence", "table1", "table2", "popout"};

std::vector<std::string> defaultColumns(const std::string& eval) {
  if (eval == "vergence")
    return {"/cards/vergence_error_median_deg", "/cards/depth_error_median",
            "/round/pointing_error_median_deg", "/verified_same_object",
            "/first5_distinct_share",           "/fixations"};
  if (eval == "table1")
    return {"/models/ico/percent", "/models/icos/percent", "/models/icos-ica/percent"};
  if (eval == "table2") return {"/bottom_up/percent", "/top_down/percent"};
  const std::string with = std::string("/") + kWithDepthTerm;
  const std::string without = std::string("/") + kWithoutDepthTerm;
  return {with + "/first_on_nearest_share", without + "/first_on_nearest_share",
          with + "/rank_correlation_order_depth"};
}

// A short readable name for a value in an id: letters, digits, '.', '-' and '_' only.
std::string slug(const std::string& text) {
  std::string out;
  for (char c : text)
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-') ? c : '_';
  return out.substr(0, 40);
}

std::string valueText(const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

// Readable settings, then 8 hex digits of their hash: stable and unique.
std::string idOf(const json& settings) {
  std::vector<std::string> parts;
  if (!settings["config"].get<std::string>().empty())
    parts.push_back(slug(fs::path(settings["config"].get<std::string>()).stem().string()));
  if (!settings["camera"].get<std::string>().empty())
    parts.push_back(slug(settings["camera"].get<std::string>()));
  for (const auto& [key, value] : settings["set"].items()) {
    const size_t dot = key.rfind('.');
    parts.push_back(
        slug(key.substr(dot == std::string::npos ? 0 : dot + 1) + "=" + valueText(value)));
  }
  if (!settings["seed"].is_null()) parts.push_back("seed" + settings["seed"].dump());
  std::string name;
  for (const std::string& p : parts) name += (name.empty() ? "" : "_") + p;
  const std::string hash = contentHash(settings.dump());  // "fnv1a64:<16 hex>"
  return (name.empty() ? "defaults" : name) + "-" + hash.substr(hash.size() - 8);
}

// "a.b.c" as the JSON pointer "/a/b/c".
json::json_pointer keyPointer(const std::string& key) {
  std::string p;
  std::istringstream in(key);
  std::string part;
  while (std::getline(in, part, '.')) p += "/" + part;
  return json::json_pointer(p);
}

std::string cell(double v) {
  if (!std::isfinite(v)) return "n/a";
  return fmt::format("{:.4g}", v);
}

}  // namespace

std::string sweepResultFile(const std::string& eval) {
  return eval == "vergence" ? VergenceOutputs::summary : eval + ".json";
}

json SweepGrid::work() const {
  json list = json::array();
  for (const SweepItem& i : items)
    list.push_back({{"id", i.id}, {"configuration", i.configuration}, {"settings", i.settings}});
  return {{"eval", eval}, {"eval_args", eval_args}, {"columns", columns}, {"items", list}};
}

SweepGrid readSweepGrid(const fs::path& file) {
  const json j = readJsonFile(file, "grid");
  const std::string where = file.string();
  auto fail = [&](const std::string& what) { throw SmartError(where + ": " + what); };
  if (!j.is_object()) fail("a grid is a JSON object with \"eval\", \"grid\" and \"columns\"");
  for (const auto& [key, value] : j.items())
    if (key != "eval" && key != "grid" && key != "columns")
      fail("unknown key \"" + key + "\" (eval, grid, columns)");
  SweepGrid g;
  g.file = file;
  if (!j.contains("eval") || !j["eval"].is_array() || j["eval"].empty())
    fail(
        "\"eval\" must be a list: the evaluation and its options, [\"vergence\", \"--scenes\", "
        "\"20\"]");
  for (const json& a : j["eval"]) {
    if (!a.is_string()) fail("\"eval\" holds " + a.dump() + ": every item must be a string");
    g.eval_args.push_back(a.get<std::string>());
  }
  g.eval = g.eval_args.front();
  g.eval_args.erase(g.eval_args.begin());
  if (std::find(kEvals.begin(), kEvals.end(), g.eval) == kEvals.end())
    fail("\"eval\" starts with \"" + g.eval + "\", expected vergence, table1, table2 or popout");
  const json grid = j.value("grid", json::object());
  if (!grid.is_object()) fail("\"grid\" must be an object of config, camera, set, seed");
  for (const auto& [key, value] : grid.items())
    if (key != "config" && key != "camera" && key != "set" && key != "seed")
      fail("unknown key \"grid." + key + "\" (config, camera, set, seed)");
  // The options the sweep gives every item itself.
  std::vector<std::string> own = {"--out", "--shard", "--jobs", "--config"};
  if (grid.contains("camera")) own.push_back("--camera");
  if (grid.contains("seed")) own.push_back("--seed");
  for (const std::string& a : g.eval_args)
    for (const std::string& o : own)
      if (a == o || a.starts_with(o + "="))
        fail("\"eval\" holds " + o + ": the sweep sets it for every item" +
             (o == "--config" ? " (give the files in grid.config)" : ""));
  auto list = [&](const char* key) {
    const json v = grid.value(key, json::array({nullptr}));
    if (!v.is_array() || v.empty())
      fail(std::string("\"grid.") + key + "\" must be a non-empty list");
    return v;
  };
  const json configs = list("config"), cameras = list("camera"), seeds = list("seed");
  // Each config file read (and refused) once, by its index in the list.
  std::vector<json> config_json;
  for (size_t c = 0; c < configs.size(); ++c) {
    const json& v = configs[c];
    if (v.is_null()) {
      config_json.push_back(json::object());
      continue;
    }
    if (!v.is_string())
      fail(fmt::format("grid.config[{}] is {}: a configuration file's path or \"\"", c, v.dump()));
    const std::string path = v.get<std::string>();
    if (path.empty()) {
      config_json.push_back(json::object());
      continue;
    }
    const fs::path full = fs::path(path).is_absolute() ? fs::path(path) : file.parent_path() / path;
    try {
      config_json.push_back(readJsonFile(full, "configuration"));
      loadConfig(full);  // every key checked, with the file named
    } catch (const SmartError& e) {
      fail(fmt::format("grid.config[{}]: {}", c, e.what()));
    }
  }
  for (size_t c = 0; c < cameras.size(); ++c)
    if (!cameras[c].is_null() && (!cameras[c].is_string() || cameras[c].get<std::string>().empty()))
      fail(fmt::format(
          "grid.camera[{}] is {}: a preset (ideal, typical, harsh) or a camera model file", c,
          cameras[c].dump()));
  for (size_t s = 0; s < seeds.size(); ++s)
    if (!seeds[s].is_null() && !seeds[s].is_number_unsigned())
      fail(fmt::format("grid.seed[{}] is {}: a whole number >= 0", s, seeds[s].dump()));
  // grid.set: each key a list of values; the product of them, keys in sorted order.
  std::vector<std::pair<std::string, json>> sets;
  if (grid.contains("set")) {
    if (!grid["set"].is_object() || grid["set"].empty())
      fail("\"grid.set\" must be an object of config keys, each with a list of values");
    for (const auto& [key, values] : grid["set"].items()) {
      if (!values.is_array() || values.empty())
        fail("grid.set." + key + " must be a non-empty list of values");
      sets.emplace_back(key, values);
    }
  }
  std::vector<json> set_values = {json::object()};
  for (const auto& [key, values] : sets) {
    std::vector<json> next;
    for (const json& partial : set_values)
      for (const json& v : values) {
        json p = partial;
        p[key] = v;
        next.push_back(p);
      }
    set_values = std::move(next);
  }
  const size_t total = configs.size() * cameras.size() * set_values.size() * seeds.size();
  if (total > kMaxItems) fail(fmt::format("{} items, at most {}", total, kMaxItems));
  for (size_t c = 0; c < configs.size(); ++c)
    for (const json& camera : cameras)
      for (const json& set : set_values) {
        // The configuration of the row: the file's keys, then the set keys over them.
        json cj = config_json[c];
        for (const auto& [key, value] : set.items()) {
          try {
            cj[keyPointer(key)] = value;
          } catch (const json::exception&) {
            fail("grid.set." + key + ": not a configuration key (a.b.c, see smart config)");
          }
        }
        SmartConfig config;
        try {
          config = configFromJson(cj, "grid.set");
        } catch (const SmartError& e) {
          fail(e.what());
        }
        for (const json& seed : seeds) {
          SweepItem item;
          item.settings = {{"config", configs[c].is_string() ? configs[c] : json("")},
                           {"camera", camera.is_string() ? camera : json("")},
                           {"set", set},
                           {"seed", seed}};
          json row = item.settings;
          row["seed"] = nullptr;
          item.id = idOf(item.settings);
          item.configuration = idOf(row);
          item.config = configJson(config);
          if (camera.is_string()) item.flags.insert(item.flags.end(), {"--camera", camera});
          if (!seed.is_null()) item.flags.insert(item.flags.end(), {"--seed", seed.dump()});
          g.items.push_back(std::move(item));
        }
      }
  std::map<std::string, size_t> seen;
  for (size_t i = 0; i < g.items.size(); ++i)
    if (!seen.emplace(g.items[i].id, i).second)
      fail(fmt::format("items {} and {} are the same ({}): a value is listed twice",
                       seen[g.items[i].id], i, g.items[i].id));
  if (j.contains("columns")) {
    if (!j["columns"].is_array() || j["columns"].empty())
      fail("\"columns\" must be a non-empty list of JSON pointers into " + sweepResultFile(g.eval));
    for (const json& c : j["columns"]) {
      if (!c.is_string() || !c.get<std::string>().starts_with("/"))
        fail("columns holds " + c.dump() + ": a JSON pointer into " + sweepResultFile(g.eval) +
             " (\"/cards/vergence_error_median_deg\")");
      try {
        json::json_pointer(c.get<std::string>());
      } catch (const json::exception& e) {
        fail("columns holds " + c.dump() + ": " + e.what());
      }
      g.columns.push_back(c.get<std::string>());
    }
  } else {
    g.columns = defaultColumns(g.eval);
  }
  return g;
}

SweepRow sweepRow(const SweepGrid& grid, const SweepItem& item, const fs::path& item_dir) {
  const fs::path file = item_dir / sweepResultFile(grid.eval);
  const json result = readJsonFile(file, "evaluation result");
  SweepRow row{item.id, {}};
  for (const std::string& c : grid.columns) {
    const json::json_pointer p(c);
    row.values.push_back(result.contains(p) && result[p].is_number() ? result[p].get<double>()
                                                                     : NAN);
  }
  return row;
}

std::string writeSweepTable(const json& work, const std::vector<SweepRow>& rows,
                            const fs::path& out_dir) {
  const auto columns = work.at("columns").get<std::vector<std::string>>();
  std::map<std::string, const SweepRow*> by_id;
  for (const SweepRow& r : rows) by_id[r.id] = &r;
  // Configurations in the grid's order, their items' rows.
  std::vector<std::string> order;
  std::map<std::string, std::vector<const SweepRow*>> of;
  std::map<std::string, json> settings_of;
  std::ostringstream items_csv;
  items_csv << "id,configuration,config,camera,set,seed";
  for (const std::string& c : columns) items_csv << "," << c;
  items_csv << "\n";
  auto csvText = [](const std::string& s) {
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  auto csvNumber = [](double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); };
  for (const json& item : work.at("items")) {
    const std::string id = item.at("id"), conf = item.at("configuration");
    const auto it = by_id.find(id);
    require(it != by_id.end(), "sweep: no result for item " + id);
    if (!of.count(conf)) {
      order.push_back(conf);
      json s = item.at("settings");
      s.erase("seed");
      settings_of[conf] = s;
    }
    of[conf].push_back(it->second);
    const json& s = item.at("settings");
    items_csv << csvText(id) << "," << csvText(conf) << "," << csvText(s.at("config")) << ","
              << csvText(s.at("camera")) << "," << csvText(s.at("set").dump()) << ","
              << (s.at("seed").is_null() ? "" : s.at("seed").dump());
    for (double v : it->second->values) items_csv << "," << csvNumber(v);
    items_csv << "\n";
  }
  std::ostringstream md, csv;
  md << "Sweep: `smart eval " << work.at("eval").get<std::string>();
  for (const json& a : work.at("eval_args")) md << " " << a.get<std::string>();
  md << "` over " << order.size() << " configurations, " << rows.size()
     << " runs (mean over seeds, [min, max] when there are several)\n\n| # | configuration | "
        "config | camera | set | seeds |";
  csv << "configuration,config,camera,set,seeds";
  for (const std::string& c : columns) {
    md << " `" << c << "` |";
    csv << "," << c << " mean," << c << " min," << c << " max";
  }
  md << "\n|---:|---|---|---|---|---:|";
  for (size_t i = 0; i < columns.size(); ++i) md << "---:|";
  md << "\n";
  csv << "\n";
  std::vector<double> plot_mean, plot_lo, plot_hi;
  for (const std::string& conf : order) {
    const json& s = settings_of[conf];
    const std::string set = s.at("set").empty() ? "" : s.at("set").dump();
    md << "| " << plot_mean.size() + 1 << " | " << conf << " | "
       << s.at("config").get<std::string>() << " | " << s.at("camera").get<std::string>() << " | "
       << set << " | " << of[conf].size() << " |";
    csv << csvText(conf) << "," << csvText(s.at("config")) << "," << csvText(s.at("camera")) << ","
        << csvText(set) << "," << of[conf].size();
    for (size_t c = 0; c < columns.size(); ++c) {
      double sum = 0, lo = INFINITY, hi = -INFINITY;
      int n = 0;
      for (const SweepRow* r : of[conf]) {
        const double v = r->values.at(c);
        if (!std::isfinite(v)) continue;
        sum += v, ++n;
        lo = std::min(lo, v), hi = std::max(hi, v);
      }
      const double mean = n > 0 ? sum / n : NAN;
      md << " " << cell(mean);
      if (n > 1) md << " [" << cell(lo) << ", " << cell(hi) << "]";
      md << " |";
      csv << "," << csvNumber(mean) << "," << csvNumber(n > 0 ? lo : NAN) << ","
          << csvNumber(n > 0 ? hi : NAN);
      if (c == 0) {
        plot_mean.push_back(mean);
        plot_lo.push_back(n > 0 ? lo : NAN);
        plot_hi.push_back(n > 0 ? hi : NAN);
      }
    }
    md << "\n";
    csv << "\n";
  }
  fs::create_directories(out_dir);
  // The plot first: written beside its name and renamed, like the tables after it.
  std::vector<std::string> labels;
  for (size_t i = 0; i < order.size(); ++i) labels.push_back(std::to_string(i + 1));
  plotBarsWithRange(out_dir / SweepOutputs::plot, labels, plot_mean, plot_lo, plot_hi,
                    {"Sweep: " + columns.front() + " per configuration (rows of sweep.md)",
                     "configuration", columns.front()});
  writeFilesAtomically({{out_dir / SweepOutputs::markdown, md.str()},
                        {out_dir / SweepOutputs::csv, csv.str()},
                        {out_dir / SweepOutputs::items_csv, items_csv.str()}});
  return md.str();
}

json sweepPartJson(const SweepGrid& grid, const EvalShard& shard,
                   const std::vector<SweepRow>& rows) {
  json part = partEnvelope("sweep", shard, grid.work(), json::object());
  json list = json::array();
  for (const SweepRow& r : rows) {
    json values = json::array();
    for (double v : r.values) values.push_back(exactJson(v));
    list.push_back({{"id", r.id}, {"values", values}});
  }
  part["rows"] = list;
  return part;
}

std::string mergeSweepParts(const std::vector<fs::path>& files, const fs::path& out_dir) {
  std::vector<SweepRow> rows;
  const std::vector<EvalPart> parts = readEvalParts(files, "sweep", {}, [](const EvalPart& p) {
    const json& items = p.json.at("work").at("items");
    const size_t columns = p.json.at("work").at("columns").size();
    size_t k = 0;
    for (const json& r : p.json.at("rows")) {
      while (k < items.size() && !p.shard.owns(static_cast<int>(k))) ++k;
      require(k < items.size() && r.at("id") == items[k].at("id"),
              "row " + r.at("id").dump() + " is not the next item of part " + p.shard.label());
      require(r.at("values").size() == columns,
              fmt::format("row {} has {} values for {} columns", r.at("id").dump(),
                          r.at("values").size(), columns));
      for (const json& v : r.at("values")) exactFromJson(v);
      ++k;
    }
    const int share = p.shard.share(static_cast<int>(items.size()));
    require(static_cast<int>(p.json.at("rows").size()) == share,
            fmt::format("part {} holds {} rows, its share of the grid is {}", p.shard.label(),
                        p.json.at("rows").size(), share));
  });
  for (const EvalPart& p : parts)
    for (const json& r : p.json.at("rows")) {
      SweepRow row{r.at("id").get<std::string>(), {}};
      for (const json& v : r.at("values")) row.values.push_back(exactFromJson(v));
      rows.push_back(std::move(row));
    }
  return writeSweepTable(parts.front().json.at("work"), rows, out_dir);
}

}  // namespace smart
