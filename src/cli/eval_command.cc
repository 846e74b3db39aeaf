// `smart eval vergence|table1|table2|popout|pursuit`: evaluations against the simulator's ground
// truth. vergence: the closed loop on hand-made and generated scenes; table1, table2, popout: the
// paper's Tables 1 and 2 and Fig. 14 (section 4.2); pursuit: moving targets. JSON on stdout, files
// in --out, progress on stderr.
#include <fmt/format.h>

#include <cstdio>
#include <iostream>

#include "cli/commands.h"
#include "cli/config_option.h"
#include "cli/local_parts.h"
#include "cli/validators.h"
#include "core/error.h"
#include "eval/attention_eval.h"
#include "eval/eval_outputs.h"
#include "eval/eval_parts.h"
#include "eval/popout_eval.h"
#include "eval/preference_eval.h"
#include "eval/pursuit_eval.h"
#include "eval/sweep.h"
#include "eval/vergence_eval.h"
#include "eval/vergence_parts.h"
#include "head/head_defaults.h"

namespace smart::cli {
namespace {

// One progress line per step for short runs, about every 5 % for long ones.
bool reportStep(int i, int n) { return n <= 20 || i == n || i % ((n + 19) / 20) == 0; }

// --shard K/N and --jobs N, as every evaluation takes them.
struct PartFlags {
  std::string shard = "0/1";
  int jobs = 1;
};

std::shared_ptr<PartFlags> addPartOptions(CLI::App& cmd, const std::string& items,
                                          const std::string& eval) {
  auto f = std::make_shared<PartFlags>();
  cmd.add_option("--shard", f->shard,
                 fmt::format("Run only part K of N (K/N, from 0/N): every N-th of the {} from the "
                             "K-th; --out gets {}-part-K-of-N.json for smart eval merge",
                             items, eval))
      ->default_val("0/1")
      ->check(CLI::Validator(
          [](std::string& text) {
            try {
              parseShard(text);
              return std::string();
            } catch (const SmartError& e) {
              return std::string(e.what());
            }
          },
          "K/N"));
  cmd.add_option("--jobs", f->jobs,
                 "Run as parts in this many processes at a time and merge them (--out DIR/parts "
                 "keeps each part and its log)")
      ->default_val(1)
      ->check(CLI::Range(1, 64));
  return f;
}

// The shard asked for; --jobs with a --shard is refused.
EvalShard shardOf(const PartFlags& f) {
  const EvalShard shard = parseShard(f.shard);
  if (f.jobs > 1 && !shard.whole())
    throw SmartError("--jobs runs every part itself: not with --shard");
  return shard;
}

// The configuration file and the flags into an evaluation's options: image size, baseline,
// camera model, saliency model, the closed loop's and the saliency's parameters, and the full
// configuration as recorded in its outputs.
template <class Options>
void applyEvalConfig(const CLI::App& cmd, const std::string& config_path, CameraModelFlags& camera,
                     Options& o) {
  SmartConfig config = loadConfigOption(config_path);
  resolveCameraFlags(cmd, config, o.width, o.height, &o.baseline_m);
  resolveCameraModelFlag(cmd, config, camera);
  o.camera = config.camera.model;
  resolveSaliencyFlags(cmd, config, o.model, "");
  o.model = std::string(saliencyModelName(config.saliency.model));
  o.params = config.vergence;
  o.saliency = config.saliency;
  o.config = configJson(config);
}

// `smart eval merge`'s work for the parts of any evaluation: the merged result on stdout as the
// evaluation itself prints it (the Markdown table of vergence, the JSON of the others).
void mergeParts(const std::vector<std::filesystem::path>& inputs, const std::string& out,
                const std::string& note = "") {
  const std::vector<std::filesystem::path> files = partFiles(inputs);
  const std::string eval = partEvaluation(files.front());
  if (eval == "vergence") {
    std::cout << mergeVergenceParts(files, out).markdown();
    std::cout << "\nwrote " << out << "/" << evalOutputList(eval) << note << "\n";
    return;
  }
  if (eval == "table1")
    std::cout << mergeTable1Parts(files, out).json().dump() << "\n";
  else if (eval == "table2")
    std::cout << mergeTable2Parts(files, out).json().dump() << "\n";
  else if (eval == "popout")
    std::cout << mergePopoutParts(files, out).json().dump() << "\n";
  else if (eval == "sweep")
    std::cout << mergeSweepParts(files, out);
  else
    throw SmartError(files.front().string() + ": parts of smart eval " + eval +
                     " cannot be merged (vergence, table1, table2, popout, sweep)");
  std::fprintf(stderr, "wrote %s/%s%s\n", out.c_str(), evalOutputList(eval).c_str(), note.c_str());
}

// With --jobs N > 1 and more than one item: the evaluation as 2N parts (fewer with fewer items)
// in child processes, N at a time, merged into out. Returns whether it ran so. Two parts per
// process: one that ends early takes the next, the load evens out (each part costs 0.6-0.8 s of
// start-up: models, EGL context, figures).
bool runAsLocalParts(const PartFlags& f, int items, const std::string& out) {
  const int parts = std::min(items, 2 * f.jobs);
  if (f.jobs <= 1 || parts <= 1) return false;
  const std::filesystem::path parts_dir = std::filesystem::path(out) / "parts";
  runLocalParts(withoutOptions(commandLine(), {"--jobs", "--out", "--shard"}), parts, f.jobs,
                parts_dir);
  std::vector<std::filesystem::path> part_dirs;
  for (int k = 0; k < parts; ++k) part_dirs.push_back(parts_dir / std::to_string(k));
  mergeParts(part_dirs, out, fmt::format(" ({} parts in {})", parts, parts_dir.string()));
  return true;
}

// The line a part ends with: where its part went and how to combine the parts.
void printPartWritten(const std::string& eval, const EvalShard& shard, const std::string& out) {
  std::fprintf(stderr,
               "part %s: wrote %s/%s; combine the %d parts with smart eval merge OUT PART...\n",
               shard.label().c_str(), out.c_str(), partFileName(eval, shard).c_str(), shard.count);
}

void registerTable1(CLI::App* eval) {
  auto* cmd =
      eval->add_subcommand("table1", "Table 1: object-preferable attention of ico, icos, icos-ica");
  auto o = std::make_shared<Table1Options>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("--images", o->images, "Rendered views of generated scenes")->default_val(300);
  cmd->add_option("--seed", o->seed, "Seed of the first scene (image i: seed + i)")->default_val(1);
  cmd->add_option("--objects", o->objects, "Objects per scene")->default_val(8);
  cmd->add_flag("!--plain-background", o->busy_background,
                "The generator's plain wall and floor instead of the busy background");
  cmd->add_option("--model", o->models, "Models to compare (repeatable)")
      ->default_str("ico icos icos-ica");
  cmd->add_option("--filters", o->ica_filters,
                  "ICA filter file of icos-ica (default: models/ica_filters_default.json)");
  cmd->add_flag("--figure-gate", o->figure_gate,
                "Gate the symmetry axes by figure and ground (not in the paper; docs/SALIENCY.md)");
  auto ior = std::make_shared<std::string>("disc");
  cmd->add_option("--ior", *ior,
                  "Inhibition of return: disc (the paper's) or proto-object (the disc and the "
                  "winner's proto-object, Walther & Koch 2006)")
      ->check(CLI::IsMember({"disc", "proto-object"}))
      ->default_str("disc");
  cmd->add_option("--out", *out, "Output folder: " + evalOutputList("table1"))
      ->check(outputFolder())
      ->required();
  auto config_path = std::make_shared<std::string>();
  addConfigOption(*cmd, *config_path);
  auto camera = std::make_shared<CameraModelFlags>();
  addCameraModelOption(*cmd, *camera);
  addCalibrationOption(*cmd, o->calibration, "the images rectified through it");
  auto parts = addPartOptions(*cmd, "images", "table1");
  cmd->callback([cmd, o, out, ior, config_path, camera, parts] {
    o->out_dir = *out;
    // The configuration's saliency section where no flag says otherwise.
    SmartConfig config = loadConfigOption(*config_path);
    resolveCameraModelFlag(*cmd, config, *camera);
    o->camera = config.camera.model;
    if (given(*cmd, "--filters")) config.saliency.ica_filter_file = o->ica_filters;
    if (given(*cmd, "--figure-gate")) config.saliency.symmetry_figure_gate = o->figure_gate;
    if (given(*cmd, "--ior")) config.saliency.scan_path.ior_shape = parseIorShape(*ior);
    o->ica_filters = config.saliency.ica_filter_file;
    o->figure_gate = config.saliency.symmetry_figure_gate;
    o->ior_shape = config.saliency.scan_path.ior_shape;
    o->saliency = config.saliency;
    o->config = configJson(config);
    // What the images were rectified through, with the configuration they were made under.
    if (!o->calibration.empty()) o->config["calibration_file"] = o->calibration;
    o->shard = shardOf(*parts);
    o->validate();
    if (runAsLocalParts(*parts, o->images, *out)) return;
    const auto result = evaluateObjectPreference(*o, [](int i, int n) {
      if (reportStep(i, n)) std::fprintf(stderr, "table1: image %d/%d\n", i, n);
    });
    std::fprintf(stderr, "table1: %d images in %.1f s\n", result.images, result.wall_s);
    std::cout << result.json().dump() << "\n";
    if (!o->shard.whole()) printPartWritten("table1", o->shard, *out);
  });
}

void registerTable2(CLI::App* eval) {
  auto* cmd =
      eval->add_subcommand("table2", "Table 2: preferred target first, bottom-up vs top-down");
  auto o = std::make_shared<Table2Options>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("--train", o->train, "Training images")->default_val(96);
  cmd->add_option("--test", o->test, "Test images")->default_val(90);
  cmd->add_option("--seed", o->seed, "Seed of the first scene")->default_val(1);
  cmd->add_option("--objects", o->objects, "Objects per scene (the target included)")
      ->default_val(8);
  cmd->add_option("--train-regions", o->train_regions,
                  "Scan-path regions judged per training image")
      ->default_val(8);
  cmd->add_option("--retries", o->modulation_retries, "Top-down re-choices per attended region")
      ->default_val(o->modulation_retries);
  cmd->add_option("--candidates", o->modulation_candidates,
                  "Strongest candidates whose top-down gain is asked before each choice")
      ->default_val(o->modulation_candidates);
  cmd->add_option("--recognition-vigilance", o->recognition_vigilance,
                  "Vigilance of the memory when judging a region")
      ->default_val(o->recognition_vigilance);
  cmd->add_option("--preference-margin", o->preference_margin,
                  "How much closer (relative mismatch) the preferred memory must be, [0, 1)")
      ->default_val(o->preference_margin);
  cmd->add_option("--model", o->model, "Saliency model: ico, icos, icos-ica")
      ->default_val(o->model);
  cmd->add_option("--out", *out, "Output folder: " + evalOutputList("table2"))
      ->check(outputFolder())
      ->required();
  auto config_path = std::make_shared<std::string>();
  addConfigOption(*cmd, *config_path);
  auto camera = std::make_shared<CameraModelFlags>();
  addCameraModelOption(*cmd, *camera);
  addCalibrationOption(*cmd, o->calibration, "the images rectified through it");
  auto parts = addPartOptions(*cmd, "test images", "table2");
  cmd->callback([cmd, o, out, config_path, camera, parts] {
    o->out_dir = *out;
    // With --config, its top-down keys where no flag says otherwise.
    SmartConfig config = loadConfigOption(*config_path);
    resolveCameraModelFlag(*cmd, config, *camera);
    o->camera = config.camera.model;
    ScanPathParams& sp = config.saliency.scan_path;
    if (!config_path->empty()) {
      if (!given(*cmd, "--retries")) o->modulation_retries = sp.max_modulation_retries;
      if (!given(*cmd, "--candidates")) o->modulation_candidates = sp.modulation_candidates;
      if (!given(*cmd, "--recognition-vigilance"))
        o->recognition_vigilance = config.memory.gain.recognition_vigilance;
    }
    sp.max_modulation_retries = o->modulation_retries;
    sp.modulation_candidates = o->modulation_candidates;
    config.memory.gain.recognition_vigilance = o->recognition_vigilance;
    config.memory.gain.preference_margin = o->preference_margin;
    config.saliency.model = parseSaliencyModel(o->model);
    o->saliency = config.saliency;
    o->art = config.memory.art;
    o->gain = config.memory.gain;
    o->config = configJson(config);
    // What the images were rectified through, with the configuration they were made under.
    if (!o->calibration.empty()) o->config["calibration_file"] = o->calibration;
    o->shard = shardOf(*parts);
    o->validate();
    if (runAsLocalParts(*parts, o->test, *out)) return;
    const auto result = evaluatePreference(*o, [](const std::string& phase, int i, int n) {
      if (reportStep(i, n)) std::fprintf(stderr, "table2: %s image %d/%d\n", phase.c_str(), i, n);
    });
    std::fprintf(stderr, "table2: %d + %d images in %.1f s\n", result.train, result.test,
                 result.wall_s);
    std::cout << result.json().dump() << "\n";
    if (!o->shard.whole()) printPartWritten("table2", o->shard, *out);
  });
}

void registerPopout(CLI::App* eval) {
  auto* cmd = eval->add_subcommand("popout", "Fig. 14: near objects pop out with the depth term");
  auto o = std::make_shared<PopoutOptions>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("--scenes", o->scenes, "Generated scenes")->default_val(20);
  cmd->add_option("--seed", o->seed, "Seed of the first scene")->default_val(1);
  cmd->add_option("--objects", o->objects, "Objects per scene")->default_val(8);
  cmd->add_option("--fixations", o->fixations, "Fixations per scene and condition")
      ->default_val(5)
      ->check(atLeast(1));
  cmd->add_option("--tau", o->tau_m, "Depth constant tau of S*exp(-z/tau), metres")
      ->default_val(o->tau_m);
  cmd->add_option("--master-regions", o->master_regions,
                  "Master-eye regions the depth term chooses among")
      ->default_val(o->master_regions);
  cmd->add_option("--model", o->model, "Saliency model: ico, icos, icos-ica")
      ->default_val("icos-ica");
  cmd->add_option("--out", *out, "Output folder: " + evalOutputList("popout"))
      ->check(outputFolder())
      ->required();
  auto config_path = std::make_shared<std::string>();
  addConfigOption(*cmd, *config_path);
  auto camera = std::make_shared<CameraModelFlags>();
  addCameraModelOption(*cmd, *camera);
  addCalibrationOption(*cmd, o->calibration, "the images rectified through it");
  auto parts = addPartOptions(*cmd, "scenes", "popout");
  cmd->callback([cmd, o, out, config_path, camera, parts] {
    o->out_dir = *out;
    SmartConfig config = loadConfigOption(*config_path);
    resolveCameraFlags(*cmd, config, o->width, o->height, &o->baseline_m);
    resolveCameraModelFlag(*cmd, config, *camera);
    o->camera = config.camera.model;
    resolveSaliencyFlags(*cmd, config, o->model, "");
    LandmarkParams& lp = config.vergence.landmark;
    if (given(*cmd, "--tau")) lp.tau_m = o->tau_m;
    if (given(*cmd, "--master-regions")) lp.master_regions = o->master_regions;
    o->tau_m = lp.tau_m;
    o->master_regions = lp.master_regions;
    o->model = std::string(saliencyModelName(config.saliency.model));
    o->params = config.vergence;
    o->saliency = config.saliency;
    o->config = configJson(config);
    // What the images were rectified through, with the configuration they were made under.
    if (!o->calibration.empty()) o->config["calibration_file"] = o->calibration;
    o->shard = shardOf(*parts);
    o->validate();
    if (runAsLocalParts(*parts, o->scenes, *out)) return;
    const auto result = evaluatePopout(*o, [](const std::string& condition, int i, int n) {
      std::fprintf(stderr, "popout: %s scene %d/%d\n", condition.c_str(), i, n);
    });
    std::cout << result.json().dump() << "\n";
    if (!o->shard.whole()) printPartWritten("popout", o->shard, *out);
  });
}

// --port and --baud: an evaluation through the firmware (the simavr bench or the real head).
void addSerialPortOptions(CLI::App& cmd, std::string& port, int& baud) {
  cmd.add_option("--port", port,
                 "Run through the firmware on this serial port (hw bench pty or the real head), "
                 "the scenes rendered at the angles it reports");
  cmd.add_option("--baud", baud, "Serial baud rate")->default_val(kDefaultBaud);
}

void registerPursuit(CLI::App* eval) {
  auto* cmd = eval->add_subcommand(
      "pursuit", "Smooth pursuit and vergence in depth of moving targets (issue 27)");
  auto o = std::make_shared<PursuitEvalOptions>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("--seeds", o->seeds,
                  "Generated trial sets: sines in azimuth at 0.2, 0.5 and 1 Hz, one in elevation, "
                  "an approach and recede")
      ->default_val(o->seeds)
      ->check(CLI::Range(0, 1000));
  cmd->add_option("--seed", o->seed, "Seed of the first trial set")->default_val(1);
  cmd->add_option("--walkers", o->walkers,
                  "Generated walking-person trials per trial set (a person crossing the room, "
                  "stopping, turning, walking back past a table object), run until it stands at "
                  "its end")
      ->default_val(o->walkers)
      ->check(CLI::Range(0, 10));
  cmd->add_option("--duration", o->duration_s,
                  "Simulated seconds per generated trial (0: 1.5 s plus two periods, at least "
                  "3 s; an approach there and back)")
      ->default_val(0)
      ->check(CLI::Range(0.0, 3600.0));
  cmd->add_option("--scene", o->scenes,
                  "A hand-made motion scene run too, its first mover the target (repeatable)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--scene-duration", o->scene_duration_s, "Simulated seconds per --scene")
      ->default_val(o->scene_duration_s)
      ->check(CLI::Range(0.001, 3600.0));
  cmd->add_option("--model", o->model, "Saliency model: ico, icos, icos-ica")
      ->default_val("icos-ica");
  cmd->add_flag("!--no-plots", o->plots, "Write no plots");
  addSerialPortOptions(*cmd, o->serial_port, o->baud);
  addCalibrationOption(*cmd, o->calibration, "the controller sees the head through it");
  cmd->add_option("--out", *out, "Output folder: " + evalOutputList("pursuit"))
      ->check(outputFolder())
      ->required();
  auto config_path = std::make_shared<std::string>();
  addConfigOption(*cmd, *config_path);
  auto camera = std::make_shared<CameraModelFlags>();
  addCameraModelOption(*cmd, *camera);
  cmd->callback([cmd, o, out, config_path, camera] {
    o->out_dir = *out;
    applyEvalConfig(*cmd, *config_path, *camera, *o);
    if (!o->calibration.empty()) o->config["calibration_file"] = o->calibration;
    if (!o->serial_port.empty()) o->config["serial_port"] = o->serial_port;
    o->validate();
    const auto result = evaluatePursuit(*o, [](int i, int n, const std::string& trial) {
      std::fprintf(stderr, "[%d/%d] %s\n", i + 1, n, trial.c_str());
    });
    std::cout << result.markdown();
    std::cout << "\nwrote " << *out << "/" << evalOutputList("pursuit") << "\n";
  });
}

// `smart eval merge OUT PART...`: the parts of a sharded evaluation into what one process would
// have written.
void registerMerge(CLI::App* eval) {
  auto* cmd = eval->add_subcommand(
      "merge", "Combine the parts of smart eval vergence|table1|table2|popout --shard K/N");
  auto out = std::make_shared<std::string>();
  auto parts = std::make_shared<std::vector<std::string>>();
  cmd->add_option("out", *out, "Output folder: what the evaluation writes over the whole work")
      ->check(outputFolder())
      ->required();
  cmd->add_option("parts", *parts,
                  "Partial results: *-part-K-of-N.json files, or folders holding them")
      ->required();
  cmd->callback([out, parts] {
    mergeParts(std::vector<std::filesystem::path>(parts->begin(), parts->end()), *out);
  });
}

}  // namespace

void registerEvalCommand(CLI::App& app) {
  auto* eval = app.add_subcommand("eval", "Evaluations against ground truth");
  eval->require_subcommand(1);
  auto* cmd =
      eval->add_subcommand("vergence", "Vergence, depth and pointing accuracy of the closed loop");
  auto o = std::make_shared<VergenceEvalOptions>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("--scenes", o->generated_scenes, "Generated scenes (besides the hand-made ones)")
      ->default_val(20);
  cmd->add_option("--seed", o->seed, "Seed of the first generated scene")->default_val(1);
  cmd->add_option("--fixations", o->fixations_per_scene, "Fixations per scene")
      ->default_val(5)
      ->check(atLeast(1));
  cmd->add_option("--max-frames", o->max_frames_per_scene, "Control frames per scene at most")
      ->default_val(o->max_frames_per_scene)
      ->check(atLeast(1));
  cmd->add_option("--scene", o->extra_scenes,
                  "Evaluate only this MJCF scene (repeatable; instead of the hand-made and "
                  "generated ones)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--model", o->model, "Saliency model: ico, icos, icos-ica")
      ->default_val("icos-ica");
  addSerialPortOptions(*cmd, o->serial_port, o->baud);
  addCalibrationOption(*cmd, o->calibration, "the controller sees the head through it");
  cmd->add_option("--out", *out, "Output folder: " + evalOutputList("vergence"))
      ->check(outputFolder())
      ->required();
  auto config_path = std::make_shared<std::string>();
  addConfigOption(*cmd, *config_path);
  auto camera = std::make_shared<CameraModelFlags>();
  addCameraModelOption(*cmd, *camera);
  auto parts = addPartOptions(*cmd, "scenes", "vergence");
  cmd->callback([cmd, o, out, config_path, camera, parts] {
    o->out_dir = *out;
    o->shard = shardOf(*parts);
    if (!o->extra_scenes.empty()) {
      o->include_hand_made = false;
      o->generated_scenes = 0;
    }
    applyEvalConfig(*cmd, *config_path, *camera, *o);
    // The configuration is read (and refused) here once, and again by every part.
    if (runAsLocalParts(*parts, vergenceWorkSize(*o), *out)) return;
    const auto result = evaluateVergence(*o, [](int i, int n, const std::string& scene,
                                                const VergenceMetrics& m) {
      std::fprintf(
          stderr,
          "[%d/%d] %-16s %3d fixations so far, cards %.3f deg, depth %.2f %%, pointing %.3f deg\n",
          i, n, scene.c_str(), m.fixations, m.card_vergence_median_deg,
          100 * m.card_depth_error_median, m.round_pointing_median_deg);
    });
    std::cout << result.markdown();
    if (!o->shard.whole()) {
      std::cout << "\npart " << o->shard.label() << " (the table covers its own scenes): wrote "
                << *out << "/" << partFileName("vergence", o->shard) << "; combine the "
                << o->shard.count << " parts with smart eval merge OUT PART...\n";
      return;
    }
    std::cout << "\nwrote " << *out << "/" << evalOutputList("vergence") << "\n";
  });
  registerMerge(eval);
  registerTable1(eval);
  registerTable2(eval);
  registerPopout(eval);
  registerPursuit(eval);
}

}  // namespace smart::cli
