// `smart eval vergence`: the closed loop on the hand-made and N generated scenes, scored against
// the simulator's ground truth; summary.json, results.md and plots in --out, progress on stderr.
#include <cstdio>
#include <iostream>

#include "cli/commands.h"
#include "eval/vergence_eval.h"

namespace smart::cli {

void registerEvalCommand(CLI::App& app) {
  auto* eval = app.add_subcommand("eval", "Evaluations against ground truth");
  eval->require_subcommand(1);
  auto* cmd = eval->add_subcommand("vergence", "Vergence, depth and pointing accuracy of the closed loop");
  auto o = std::make_shared<VergenceEvalOptions>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("--scenes", o->generated_scenes, "Generated scenes (besides the hand-made ones)")->default_val(20);
  cmd->add_option("--seed", o->seed, "Seed of the first generated scene")->default_val(1);
  cmd->add_option("--fixations", o->fixations_per_scene, "Fixations per scene")->default_val(5);
  cmd->add_option("--model", o->model, "Saliency model: ico, icos, icos-ica")->default_val("icos-ica");
  cmd->add_option("--port", o->serial_port,
                  "Run through the firmware on this serial port (hw bench pty or the real head), "
                  "the scenes rendered at the angles it reports");
  cmd->add_option("--baud", o->baud, "Serial baud rate")->default_val(57600);
  cmd->add_option("--out", *out, "Output folder")->required();
  cmd->callback([o, out] {
    o->out_dir = *out;
    const auto result = evaluateVergence(*o, [](int i, int n, const std::string& scene, const VergenceMetrics& m) {
      std::fprintf(stderr, "[%d/%d] %-16s %3d fixations so far, cards %.3f deg, depth %.2f %%, pointing %.3f deg\n",
                   i, n, scene.c_str(), m.fixations, m.card_vergence_median_deg,
                   100 * m.card_depth_error_median, m.round_pointing_median_deg);
    });
    std::cout << result.markdown();
    std::cout << "\nwrote " << *out << "/summary.json, results.md, vergence_error_cards.png, "
              << "depth_estimated_vs_true.png, convergence_time.png\n";
  });
}

}  // namespace smart::cli
