// The files each evaluation writes into its output folder, named once: the evaluations, their
// merges and the command line's "wrote ..." lines all use these.
#pragma once

#include <string>
#include <string_view>

namespace smart {

struct VergenceOutputs {
  static constexpr const char* summary = "summary.json";
  static constexpr const char* results = "results.md";
  static constexpr const char* error_cards = "vergence_error_cards.png";
  static constexpr const char* depth_scatter = "depth_estimated_vs_true.png";
  static constexpr const char* convergence = "convergence_time.png";
};

struct Table1Outputs {
  static constexpr const char* json = "table1.json";
  static constexpr const char* markdown = "table1.md";
  static constexpr const char* fig11 = "fig11_scan_paths.png";
};

struct Table2Outputs {
  static constexpr const char* json = "table2.json";
  static constexpr const char* markdown = "table2.md";
  static constexpr const char* fig12 = "fig12_training.png";
  static constexpr const char* fig13 = "fig13_preferred_target.png";
};

struct PopoutOutputs {
  static constexpr const char* json = "popout.json";
  static constexpr const char* markdown = "popout.md";
  static constexpr const char* fig14 = "fig14_stereo_saliency.png";
};

struct SweepOutputs {
  static constexpr const char* markdown = "sweep.md";
  static constexpr const char* csv = "sweep.csv";
  static constexpr const char* items_csv = "sweep_items.csv";
  static constexpr const char* plot = "sweep.png";
};

struct PursuitOutputs {
  static constexpr const char* summary = "summary.json";
  static constexpr const char* results = "results.md";
  static constexpr const char* plots = "plots/TRIAL.png";
  static constexpr const char* scenes = "scenes/TRIAL.xml";
};

// "summary.json, results.md, ..." of evaluation `eval` (vergence, table1, table2, popout,
// pursuit or sweep); empty for another name.
inline std::string evalOutputList(std::string_view eval) {
  auto list = [](auto... names) {
    std::string s;
    ((s += (s.empty() ? "" : ", ") + std::string(names)), ...);
    return s;
  };
  using V = VergenceOutputs;
  if (eval == "vergence")
    return list(V::summary, V::results, V::error_cards, V::depth_scatter, V::convergence);
  if (eval == "table1")
    return list(Table1Outputs::json, Table1Outputs::markdown, Table1Outputs::fig11);
  if (eval == "table2")
    return list(Table2Outputs::json, Table2Outputs::markdown, Table2Outputs::fig12,
                Table2Outputs::fig13);
  if (eval == "popout")
    return list(PopoutOutputs::json, PopoutOutputs::markdown, PopoutOutputs::fig14);
  if (eval == "pursuit")
    return list(PursuitOutputs::summary, PursuitOutputs::results, PursuitOutputs::plots,
                PursuitOutputs::scenes);
  if (eval == "sweep")
    return list(SweepOutputs::markdown, SweepOutputs::csv, SweepOutputs::items_csv,
                SweepOutputs::plot);
  return "";
}

}  // namespace smart
