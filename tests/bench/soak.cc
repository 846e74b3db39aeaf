// smart_soak: the closed loop for many control frames on one scene, as `smart run` runs it (the
// simulated head, its JSON Lines log), printing the process's resident memory (VmRSS) every
// --every frames and its growth after the first 1,000: issue 30's soak figure (scripts/soak).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <string>

#include "backends/backend_factory.h"
#include "controllers/vergence_controller.h"
#include "core/error.h"
#include "core/memory_policy.h"
#include "eval/run_log.h"
#include "saliency/saliency_params.h"

namespace {

// Resident set size in kB, from /proc/self/status.
long residentKb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  smart::useFixedMmapThreshold();  // as smart's main does
  CLI::App app{"The closed loop for many frames, printing its resident memory", "smart_soak"};
  std::string scene, log;
  int frames = 20000, every = 1000, baseline_frames = 1000;
  app.add_option("--scene", scene, "Scene MJCF file")->required();
  app.add_option("--frames", frames, "Control frames to run")->check(CLI::Range(1, 100000000));
  app.add_option("--every", every, "Print the memory every this many frames")
      ->check(CLI::Range(1, 100000000));
  app.add_option("--log", log, "JSON Lines log, as smart run --log writes it (default: none)");
  CLI11_PARSE(app, argc, argv);
  try {
    smart::BackendOptions options;
    options.scene = scene;
    smart::Backend backend = smart::makeBackend(options);
    smart::VergenceController controller(*backend.head, backend.kinematics, {},
                                         smart::SaliencyParams{});
    smart::RunLog run_log(log, backend.truth.get(), scene);
    long baseline_kb = -1, peak_growth_kb = 0;
    std::printf(
        "| frames | fixations | RSS (MB) | growth since frame %d (MB) |\n|---|---|---|---|\n",
        baseline_frames);
    for (int k = 1; k <= frames; ++k) {
      controller.step(&run_log);
      if (k == baseline_frames) baseline_kb = residentKb();
      if (k % every == 0 || k == frames) {
        const long kb = residentKb();
        if (baseline_kb >= 0) peak_growth_kb = std::max(peak_growth_kb, kb - baseline_kb);
        std::printf("| %d | %d | %.1f | %s |\n", k, controller.summary().fixations, kb / 1024.0,
                    baseline_kb >= 0 ? std::to_string((kb - baseline_kb) / 1024.0).c_str() : "-");
        std::fflush(stdout);
      }
    }
    run_log.finish(controller.summary());
    std::printf("\n%s: %d frames, RSS growth after frame %d: %.2f MB at most\n", scene.c_str(),
                frames, baseline_frames, peak_growth_kb / 1024.0);
  } catch (const smart::SmartError& e) {
    std::fprintf(stderr, "smart_soak: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
