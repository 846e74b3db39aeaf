// `smart run`: the closed loop (the main job): attention, landmark verification, vergence and
// depth on a head backend, logged as JSON Lines, optionally recorded, timings per stage printed.
#include <cstdio>
#include <iostream>
#include <optional>

#include "attention/memory_file.h"
#include "attention/preference_modulator.h"
#include "cli/backend_options.h"
#include "cli/commands.h"
#include "cli/config_option.h"
#include "cli/validators.h"
#include "controllers/observer_list.h"
#include "controllers/vergence_controller.h"
#include "core/error.h"
#include "eval/run_log.h"
#include "saliency/saliency_params.h"
#include "viewer/frame_recorder.h"

namespace smart::cli {
namespace {

struct RunArgs {
  BackendOptions backend;
  CameraModelFlags camera;
  int fixations = 5;
  int max_frames = 0;  // 0: 40 frames per fixation
  std::string memory, log, record, model = "icos-ica", filters, config;
  uint64_t seed = 0;
  double duration_s = 0;  // 0: until the fixations are made
  bool log_frames = false;
};

// Prints progress on stderr: one line per fixation or rejection, as they happen.
class ProgressPrinter : public VergenceObserver {
 public:
  explicit ProgressPrinter(int total) : total_(total) {}
  void onFixation(const FixationEvent& f) override {
    std::fprintf(stderr, "[%d/%d] t=%.2fs fixation: %s master, depth %.3f m, %d frames\n",
                 f.index + 1, total_, f.t,
                 std::string(kEyeNames[static_cast<int>(f.master)]).c_str(), f.depth_m, f.frames);
  }
  void onRejection(const RejectionEvent& r) override {
    std::fprintf(stderr, "        t=%.2fs rejected (%.0f, %.0f): %s\n", r.t, r.region.x, r.region.y,
                 r.reason.c_str());
  }
  void onPursuit(const PursuitEvent& p) override {
    if (p.kind == PursuitEvent::Kind::CatchUp) return;  // many: in the log only
    std::fprintf(stderr, "        t=%.2fs %s%s%s\n", p.t,
                 kPursuitEventNames[static_cast<int>(p.kind)], p.reason.empty() ? "" : ": ",
                 p.reason.c_str());
  }
  void onLinkOutage(const LinkOutage& o) override {
    std::fprintf(stderr, "        t=%.2fs link to the head down %.2f s (%s), resumed\n",
                 o.ended_at_s, o.duration_s, o.request.c_str());
  }

 private:
  int total_;
};

void runClosedLoop(const CLI::App& cmd, RunArgs a) {
  SmartConfig config = loadConfigOption(a.config);
  resolveCameraFlags(cmd, config, a.backend.width, a.backend.height, &a.backend.baseline);
  resolveCameraModelFlag(cmd, config, a.camera);
  a.backend.camera = config.camera.model;
  resolveSaliencyFlags(cmd, config, a.model, a.filters);
  Backend backend = makeBackend(a.backend);
  if (a.seed != 0) {
    // A seeded start pose: the eyes and neck a few degrees off, so runs differ but repeat.
    backend.head->placeAt(seededStartPose(a.seed));
  }
  const SaliencyParams& saliency = config.saliency;
  std::optional<PreferenceMemory> memory;
  std::optional<PreferenceModulator> modulator;
  if (!a.memory.empty()) {
    memory.emplace(loadPreferenceMemory(a.memory, saliencyFeatureLayout()));
    memory->setGainParams(config.memory.gain);
    modulator.emplace(*memory);
  }
  const VergenceParams& params = config.vergence;
  VergenceController controller(*backend.head, backend.kinematics, params, saliency,
                                modulator ? &*modulator : nullptr);
  RunLog log(a.log, backend.truth.get(), a.backend.scene);
  log.setFrameLines(a.log_frames);
  ProgressPrinter progress(a.fixations);
  std::optional<FrameRecorder> recorder;
  if (!a.record.empty()) recorder.emplace(a.record, 1.0 / params.control_period_s, backend.world);
  ObserverList observers;
  observers.add(&log);
  observers.add(&progress);
  if (recorder) observers.add(&*recorder);

  const int max_frames = a.max_frames > 0 ? a.max_frames : 40 * a.fixations;
  const RunSummary s = a.duration_s > 0 ? controller.runFor(a.duration_s, &observers)
                                        : controller.run(a.fixations, max_frames, &observers);
  backend.head->stop();
  log.finish(s, {{"backend", a.backend.backend},
                 {"scene", a.backend.scene},
                 {"model", std::string(saliencyModelName(saliency.model))},
                 {"config", configJson(config)}});

  std::printf(
      "%d fixations, %d rejected, %d abandoned in %d control frames (%.2f s on the %s clock)%s\n",
      s.fixations, s.rejections, s.abandoned, s.frames, s.head_s,
      backend.head->name() == "sim" ? "simulation" : "head's",
      log.linkOutages() > 0 ? (", " + std::to_string(log.linkOutages()) + " link outages").c_str()
                            : "");
  if (s.pursuits > 0)
    std::printf("%d pursuits of a moving target, %d catch-up saccades\n", s.pursuits, s.catch_ups);
  std::printf("wall %.2f s: %.1f control frames per second\n", s.wall_s,
              s.wall_s > 0 ? s.frames / s.wall_s : 0.0);
  std::printf(
      "median ms per stage: grab %.2f | saliency (both eyes) %.2f | select %.2f | track %.2f | "
      "command+physics %.2f | whole frame %.2f\n",
      s.median.grab_ms, s.median.saliency_ms, s.median.select_ms, s.median.track_ms,
      s.median.command_ms, s.median.total_ms);
  for (const FixationRecord& r : log.fixations()) {
    std::printf("  #%d %-5s depth %.3f m", r.event.index,
                std::string(kEyeNames[static_cast<int>(r.event.master)]).c_str(), r.event.depth_m);
    if (r.truth)
      std::printf("  gt %-14s %.3f m  vergence err %.3f deg  pointing %.2f/%.2f deg",
                  r.truth->object.c_str(), r.truth->depth_m, r.truth->vergence_error_deg,
                  r.truth->pointing_error_deg[0], r.truth->pointing_error_deg[1]);
    std::printf("\n");
  }
  if (!a.log.empty()) std::printf("log: %s\n", a.log.c_str());
  if (recorder)
    std::printf("recording: %s (%d frames, vergence.avi)\n", a.record.c_str(),
                recorder->framesWritten());
}

}  // namespace

void registerRunCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Closed-loop attention and vergence on a head (headless)");
  auto args = std::make_shared<RunArgs>();
  addBackendOptions(*cmd, args->backend);
  cmd->add_option("--fixations", args->fixations, "Fixations to make")
      ->default_val(5)
      ->check(atLeast(1));
  cmd->add_option("--max-frames", args->max_frames,
                  "Give up after this many control frames (0: 40 per fixation)")
      ->check(atLeast(0));
  cmd->add_option("--memory", args->memory, "Top-down preference memory file (smart train)");
  cmd->add_option("--model", args->model, "Saliency model: ico, icos, icos-ica")
      ->default_val("icos-ica");
  cmd->add_option("--filters", args->filters,
                  "ICA filter file (default: models/ica_filters_default)");
  cmd->add_option("--seed", args->seed, "Seed of the start pose (0: all joints at zero)")
      ->default_val(0);
  auto* log =
      cmd->add_option("--log", args->log, "JSON Lines log of every event")->check(outputFile());
  cmd->add_option("--duration", args->duration_s,
                  "Run this many seconds of the head's time whatever the fixations (pursuing "
                  "what moves); 0: until --fixations are made")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--log-frames", args->log_frames,
                "One log line per control frame: t, state, joint angles, the target and its truth")
      ->needs(log);
  cmd->add_option("--record", args->record,
                  "Folder for per-frame PNGs and vergence.avi: what smart view shows")
      ->check(outputFolder());
  addConfigOption(*cmd, args->config);
  addCameraModelOption(*cmd, args->camera);
  cmd->callback([cmd, args] { runClosedLoop(*cmd, *args); });
}

}  // namespace smart::cli
