#include "eval/attention_eval.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "eval/eval_outputs.h"
#include "eval/eval_parts.h"
#include "eval/paper_figures.h"
#include "eval/paper_scenes.h"
#include "saliency/ica_filters.h"
#include "saliency/saliency_map_builder.h"
#include "saliency/scan_path_drawing.h"
#include "sim/egl_context.h"
#include "sim/ground_truth.h"

namespace smart {
namespace {

// The paper's Table 1 (100 images: the totals are out of 500 areas).
struct PaperRow {
  const char* model;
  std::array<int, kTable1Ranks> per_rank;
  int total;
  double percent;
};
constexpr PaperRow kPaperTable1[] = {{"ico", {143, 103, 64, 47, 28}, 385, 77.0},
                                     {"icos", {150, 104, 77, 57, 32}, 420, 84.0},
                                     {"icos-ica", {165, 106, 68, 66, 46}, 451, 90.2}};

const PaperRow* paperRow(const std::string& model) {
  for (const PaperRow& row : kPaperTable1)
    if (model == row.model) return &row;
  return nullptr;
}

void addMisses(const nlohmann::json& j, Table1Misses& m) {
  for (const auto& [surface, n] : j.at("surface").items()) m.surface[surface] += n.get<int>();
  m.beside_object += j.at("beside_object").get<int>();
  m.pillar_again += j.at("pillar_again").get<int>();
}

void addMisses(const Table1Misses& from, Table1Misses& to) {
  for (const auto& [surface, n] : from.surface) to.surface[surface] += n;
  to.beside_object += from.beside_object;
  to.pillar_again += from.pillar_again;
}

// Adds one part's counts (read by addTable1Counts below, the same models in the same order) to
// the sums.
void addPartCounts(const Table1Result& part, Table1Result& sums) {
  require(part.models.size() == sums.models.size(),
          "counts of " + std::to_string(part.models.size()) + " models, the work has " +
              std::to_string(sums.models.size()));
  for (size_t m = 0; m < sums.models.size(); ++m) {
    const ModelObjectCounts& from = part.models[m];
    ModelObjectCounts& to = sums.models[m];
    require(from.model == to.model, "model " + from.model + " where the work has " + to.model);
    for (int k = 0; k < kTable1Ranks; ++k) {
      to.per_rank[k] += from.per_rank[k];
      to.per_rank_tolerant[k] += from.per_rank_tolerant[k];
    }
    addMisses(from.misses, to.misses);
  }
  for (size_t f = 0; f < kConspicuityMaps.size(); ++f) {
    sums.single_map_on_objects[f] += part.single_map_on_objects[f];
    addMisses(part.single_map_misses[f], sums.single_map_misses[f]);
  }
  sums.single_map_done = sums.single_map_done || part.single_map_done;
}

// A part's raw counts (no totals or shares: those follow from the sums).
nlohmann::json table1Counts(const Table1Result& r) {
  nlohmann::json models = nlohmann::json::array();
  for (const ModelObjectCounts& m : r.models)
    models.push_back({{"model", m.model},
                      {"per_rank", m.per_rank},
                      {"per_rank_tolerant", m.per_rank_tolerant},
                      {"misses", m.misses.json()}});
  nlohmann::json single = nlohmann::json::array();
  for (size_t f = 0; f < kConspicuityMaps.size(); ++f)
    single.push_back(
        {{"on_objects", r.single_map_on_objects[f]}, {"misses", r.single_map_misses[f].json()}});
  return {{"images", r.images},
          {"models", models},
          {"single_map_done", r.single_map_done},
          {"single_map", single}};
}

// Adds a part's counts to r (whose models are those of the work, in its order).
void addTable1Counts(const nlohmann::json& j, Table1Result& r) {
  const nlohmann::json& models = j.at("models");
  require(models.size() == r.models.size(), "counts of " + std::to_string(models.size()) +
                                                " models, the work has " +
                                                std::to_string(r.models.size()));
  for (size_t m = 0; m < r.models.size(); ++m) {
    const nlohmann::json& c = models.at(m);
    require(c.at("model").get<std::string>() == r.models[m].model,
            "model " + c.at("model").dump() + " where the work has " + r.models[m].model);
    const auto per_rank = c.at("per_rank").get<std::array<int, kTable1Ranks>>();
    const auto tolerant = c.at("per_rank_tolerant").get<std::array<int, kTable1Ranks>>();
    for (int k = 0; k < kTable1Ranks; ++k) {
      r.models[m].per_rank[k] += per_rank[k];
      r.models[m].per_rank_tolerant[k] += tolerant[k];
    }
    addMisses(c.at("misses"), r.models[m].misses);
  }
  const nlohmann::json& single = j.at("single_map");
  require(single.size() == kConspicuityMaps.size(), "single_map must list 4 maps");
  for (size_t f = 0; f < kConspicuityMaps.size(); ++f) {
    r.single_map_on_objects[f] += single.at(f).at("on_objects").get<int>();
    addMisses(single.at(f).at("misses"), r.single_map_misses[f]);
  }
  r.single_map_done = r.single_map_done || j.at("single_map_done").get<bool>();
}

// Totals and shares of r.images images.
void finishTable1Counts(Table1Result& r) {
  for (ModelObjectCounts& m : r.models) {
    m.total = 0;
    m.total_tolerant = 0;
    for (int c : m.per_rank) m.total += c;
    for (int c : m.per_rank_tolerant) m.total_tolerant += c;
    m.percent = r.images > 0 ? 100.0 * m.total / (kTable1Ranks * r.images) : 0;
    m.percent_tolerant = r.images > 0 ? 100.0 * m.total_tolerant / (kTable1Ranks * r.images) : 0;
  }
}

}  // namespace

void countTable1Misses(const RenderedView& view, const std::vector<AttendedRegion>& regions,
                       const std::array<bool, kTable1Ranks>& on, Table1Misses& misses) {
  const cv::Mat& seg = view.frame.left.segmentation;
  const auto beside = regionsOnObjects(seg, regions, kTable1BesidePx);
  std::array<int, kTable1Ranks> pillars_hit{};
  int pillars = 0;
  for (size_t k = 0; k < regions.size() && k < on.size(); ++k) {
    if (on[k]) continue;
    const double x = std::clamp<double>(std::lround(regions[k].x), 0, seg.cols - 1);
    const double y = std::clamp<double>(std::lround(regions[k].y), 0, seg.rows - 1);
    const AxisHit hit = castCameraRay(*view.head, Eye::Left, view.ray(Eye::Left, x + 0.5, y + 0.5));
    const std::string surface = worldSurfaceOf(*view.head, hit);
    ++misses.surface[surface];
    misses.beside_object += beside[k];
    if (surface == "pillar") {
      const auto end = pillars_hit.begin() + pillars;
      if (std::find(pillars_hit.begin(), end, hit.geom) != end)
        ++misses.pillar_again;
      else
        pillars_hit[pillars++] = hit.geom;
    }
  }
}

nlohmann::json Table1Misses::json() const {
  return {{"surface", surface}, {"beside_object", beside_object}, {"pillar_again", pillar_again}};
}

void Table1Options::validate() const {
  require(images >= 1, "table1: --images must be at least 1, got " + std::to_string(images));
  require(objects >= 1 && objects <= 64,
          "table1: --objects must be 1..64, got " + std::to_string(objects));
  require(!models.empty(), "table1: no model given");
  for (const std::string& m : models) parseSaliencyModel(m);  // throws naming the bad model
}

std::array<bool, kTable1Ranks> regionsOnObjects(const cv::Mat& segmentation,
                                                const std::vector<AttendedRegion>& regions,
                                                int tolerance_px) {
  require(segmentation.type() == CV_16UC1, "table1: segmentation must be CV_16UC1");
  require(tolerance_px >= 0, "table1: tolerance must be >= 0 pixels");
  std::array<bool, kTable1Ranks> on{};
  for (size_t k = 0; k < regions.size() && k < on.size(); ++k) {
    const int col = static_cast<int>(std::lround(regions[k].x));
    const int row = static_cast<int>(std::lround(regions[k].y));
    for (int dy = -tolerance_px; dy <= tolerance_px && !on[k]; ++dy)
      for (int dx = -tolerance_px; dx <= tolerance_px && !on[k]; ++dx) {
        const int x = col + dx, y = row + dy;
        on[k] = dx * dx + dy * dy <= tolerance_px * tolerance_px && x >= 0 && y >= 0 &&
                x < segmentation.cols && y < segmentation.rows &&
                segmentation.at<uint16_t>(y, x) != 0;
      }
  }
  return on;
}

Table1Result evaluateObjectPreference(const Table1Options& o,
                                      const std::function<void(int, int)>& progress) {
  o.validate();
  const auto calibration = readCalibrationFor(o.calibration, o.width, o.height);
  if (!o.out_dir.empty()) requireWritableDir(o.out_dir, "table1");
  const auto start = std::chrono::steady_clock::now();
  sharedEglContext();
  std::vector<SaliencyMapBuilder> builders;
  std::vector<SaliencyParams> params;
  Table1Result result;
  result.images = o.shard.share(o.images);
  if (!o.config.is_null()) result.settings["config"] = o.config;
  result.settings.update(
      {{"busy_background", o.busy_background},
       {"ica_filters", o.ica_filters.empty() ? "default" : o.ica_filters.string()},
       {"figure_gate", o.figure_gate},
       {"ior", std::string(iorShapeName(o.ior_shape))}});
  // The filter file may be a scratch file gone after the run: its own account of what it was
  // learned from says which filters they were.
  if (std::find(o.models.begin(), o.models.end(), "icos-ica") != o.models.end())
    result.settings["ica_filters_trained_on"] =
        readIcaFilters(o.ica_filters.empty() ? defaultIcaFilterFile() : o.ica_filters).trained_on;
  for (const std::string& m : o.models) {
    SaliencyParams p = o.saliency;
    p.model = parseSaliencyModel(m);
    p.ica_filter_file = o.ica_filters;
    p.symmetry_figure_gate = o.figure_gate;
    p.scan_path.ior_shape = o.ior_shape;
    params.push_back(p);
    builders.emplace_back(p);
    result.models.push_back({m});
  }
  ScratchDir scenes("smart-table1");
  SaliencyMaps maps, single;
  std::vector<FigurePanel> fig_paths, fig_maps;
  int done = 0;
  for (int i = 0; i < o.images; ++i) {
    if (!o.shard.owns(i)) continue;
    SceneGeneratorOptions g;
    g.seed = o.seed + i;
    g.objects = o.objects;
    g.busy_background = o.busy_background;
    const auto scene = writeGeneratedScene(scenes.path(), "scene.xml", g);
    const RenderedView view =
        renderRestView(scene, o.width, o.height, o.camera, calibration ? &*calibration : nullptr);
    for (size_t m = 0; m < builders.size(); ++m) {
      builders[m].compute(view.frame.left.color, maps);
      const auto regions = computeScanPath(maps, kTable1Ranks, params[m].scan_path);
      const auto on = regionsOnObjects(view.frame.left.segmentation, regions);
      const auto near = regionsOnObjects(view.frame.left.segmentation, regions, kTable1TolerancePx);
      for (int k = 0; k < kTable1Ranks; ++k) {
        result.models[m].per_rank[k] += on[k];
        result.models[m].per_rank_tolerant[k] += near[k];
      }
      countTable1Misses(view, regions, on, result.models[m].misses);
      if (params[m].model == SaliencyModel::IcosIca) {
        // Each conspicuity map alone as the SM: which features prefer objects on these scenes.
        single = maps;
        const auto planes = maps.conspicuityMaps();
        static_assert(std::tuple_size_v<decltype(planes)> == kConspicuityMaps.size());
        for (size_t f = 0; f < planes.size(); ++f) {
          single.saliency = *planes[f];
          const auto single_regions = computeScanPath(single, kTable1Ranks, params[m].scan_path);
          const auto single_on = regionsOnObjects(view.frame.left.segmentation, single_regions);
          for (bool b : single_on) result.single_map_on_objects[f] += b;
          countTable1Misses(view, single_regions, single_on, result.single_map_misses[f]);
        }
        result.single_map_done = true;
      }
      if (i == 0) {  // Fig. 11: the three models' scan paths on the first scene
        fig_paths.push_back({drawScanPath(view.frame.left.color, regions),
                             o.models[m] + " scan path (seed " + std::to_string(o.seed) + ")"});
        fig_maps.push_back({mapPanelImage(maps.saliency, view.frame.left.color.size()),
                            o.models[m] + " saliency map"});
      }
    }
    if (progress) progress(++done, result.images);
  }
  finishTable1Counts(result);
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (o.out_dir.empty()) return result;
  if (o.shard.owns(0))
    writeFigure(o.out_dir / Table1Outputs::fig11,
                "Fig. 11: first five salient areas of the three bottom-up models",
                {fig_paths, fig_maps}, {320, 240});
  if (o.shard.whole()) {
    writeTextAtomically(o.out_dir / Table1Outputs::json, result.json().dump(2) + "\n");
    writeTextAtomically(o.out_dir / Table1Outputs::markdown, result.markdown());
    return result;
  }
  const nlohmann::json work = {{"images", o.images},        {"seed", o.seed},
                               {"objects", o.objects},      {"busy_background", o.busy_background},
                               {"models", o.models},        {"image", {o.width, o.height}},
                               {"camera", o.camera.preset}, {"calibration", o.calibration}};
  nlohmann::json part = partEnvelope("table1", o.shard, work, result.settings);
  part["counts"] = table1Counts(result);
  if (o.shard.owns(0)) addPartFigure(part, o.out_dir / Table1Outputs::fig11);
  writeTextAtomically(o.out_dir / partFileName("table1", o.shard), part.dump() + "\n");
  return result;
}

Table1Result mergeTable1Parts(const std::vector<std::filesystem::path>& files,
                              const std::filesystem::path& out_dir) {
  // Each part's counts are read once, on their own; summed once the parts are known to be one
  // work's.
  std::map<std::filesystem::path, Table1Result> counts_of;
  const std::vector<EvalPart> parts = readEvalParts(files, "table1", {}, [&](const EvalPart& p) {
    const nlohmann::json& counts = p.json.at("counts");
    Table1Result& r = counts_of[p.file];
    for (const nlohmann::json& m : counts.at("models"))
      r.models.push_back({m.at("model").get<std::string>()});
    addTable1Counts(counts, r);
    const int share = p.shard.share(p.json.at("work").at("images").get<int>());
    r.images = counts.at("images").get<int>();
    require(r.images == share, "part " + p.shard.label() + " counts " + std::to_string(r.images) +
                                   " images, its share of the work is " + std::to_string(share));
  });
  Table1Result result;
  result.images = parts.front().json.at("work").at("images").get<int>();
  result.settings = parts.front().json.at("config");
  for (const ModelObjectCounts& m : counts_of.at(parts.front().file).models)
    result.models.push_back({m.model});
  for (const EvalPart& p : parts) addPartCounts(counts_of.at(p.file), result);
  finishTable1Counts(result);
  std::filesystem::create_directories(out_dir);
  writeFilesAtomically(
      {{out_dir / Table1Outputs::fig11, partFigure(parts.front(), Table1Outputs::fig11)},
       {out_dir / Table1Outputs::json, result.json().dump(2) + "\n"},
       {out_dir / Table1Outputs::markdown, result.markdown()}});
  return result;
}

nlohmann::json Table1Result::json() const {
  nlohmann::json models_json = nlohmann::json::object();
  for (const ModelObjectCounts& m : models)
    models_json[m.model] = {{"per_rank", m.per_rank},
                            {"total", m.total},
                            {"percent", std::round(m.percent * 10) / 10},
                            {"within_4px",
                             {{"per_rank", m.per_rank_tolerant},
                              {"total", m.total_tolerant},
                              {"percent", std::round(m.percent_tolerant * 10) / 10}}},
                            {"misses", m.misses.json()}};
  if (!single_map_done)
    return {{"images", images}, {"settings", settings}, {"models", models_json}};
  nlohmann::json single = nlohmann::json::object();
  for (size_t f = 0; f < kConspicuityMaps.size(); ++f)
    single[kConspicuityMaps[f]] = {
        {"total", single_map_on_objects[f]},
        {"percent", std::round(1000.0 * single_map_on_objects[f] / (kTable1Ranks * images)) / 10},
        {"misses", single_map_misses[f].json()}};
  return {
      {"images", images}, {"settings", settings}, {"models", models_json}, {"single_map", single}};
}

std::string Table1Result::markdown() const {
  // One column per model with the paper's figure beside it ("-" for a model the paper lacks).
  std::ostringstream md;
  md << "| salient area |";
  for (const ModelObjectCounts& m : models) md << " `" << m.model << "` | paper |";
  md << "\n|---|";
  for (size_t i = 0; i < models.size(); ++i) md << "---:|---:|";
  md << "\n";
  static const char* kOrdinal[] = {"1st", "2nd", "3rd", "4th", "5th"};
  auto row = [&](const std::string& label,
                 const std::function<std::string(const ModelObjectCounts&)>& ours,
                 const std::function<std::string(const PaperRow&)>& paper) {
    md << "| " << label << " |";
    for (const ModelObjectCounts& m : models) {
      const PaperRow* p = paperRow(m.model);
      md << " " << ours(m) << " | " << (p ? paper(*p) : "-") << " |";
    }
    md << "\n";
  };
  for (int k = 0; k < kTable1Ranks; ++k)
    row(
        std::string(kOrdinal[k]) + " SA",
        [k](const ModelObjectCounts& m) { return std::to_string(m.per_rank[k]); },
        [k](const PaperRow& p) { return std::to_string(p.per_rank[k]); });
  row(
      "total (ours of " + std::to_string(kTable1Ranks * images) + ", paper of 500)",
      [](const ModelObjectCounts& m) { return std::to_string(m.total); },
      [](const PaperRow& p) { return std::to_string(p.total); });
  auto percent = [](double v) {
    char b[24];
    std::snprintf(b, sizeof b, "%.1f %%", v);
    return std::string(b);
  };
  row(
      "share on objects",
      [&](const ModelObjectCounts& m) { return "**" + percent(m.percent) + "**"; },
      [&](const PaperRow& p) { return percent(p.percent); });
  row(
      "share with an object within 4 px of the centre",
      [&](const ModelObjectCounts& m) { return percent(m.percent_tolerant); },
      [](const PaperRow&) { return std::string("-"); });
  // Where the misses landed, for each model and (when computed) each conspicuity map alone.
  md << "\n| areas off every object | misses |";
  for (const char* surface : kWorldSurfaces) md << " " << surface << " |";
  md << " within " << kTable1BesidePx << " px of an object | pillar attended before |\n|---|---:|";
  for (size_t i = 0; i < kWorldSurfaces.size(); ++i) md << "---:|";
  md << "---:|---:|\n";
  auto miss_row = [&](const std::string& label, const Table1Misses& misses) {
    int all = 0;
    for (const auto& [surface, n] : misses.surface) all += n;
    md << "| " << label << " | " << all << " |";
    for (const char* surface : kWorldSurfaces) {
      const auto it = misses.surface.find(surface);
      md << " " << (it == misses.surface.end() ? 0 : it->second) << " |";
    }
    md << " " << misses.beside_object << " | " << misses.pillar_again << " |\n";
  };
  for (const ModelObjectCounts& m : models) miss_row("`" + m.model + "`", m.misses);
  if (single_map_done)
    for (size_t f = 0; f < kConspicuityMaps.size(); ++f)
      miss_row(std::string(kConspicuityMaps[f]) + " alone (`icos-ica`'s map)",
               single_map_misses[f]);
  return md.str();
}

}  // namespace smart
