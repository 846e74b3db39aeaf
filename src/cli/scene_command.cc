// `smart scene`: writes a procedurally generated cluttered scene, or a walking person's (same
// seed, same file).
#include <iostream>

#include "cli/commands.h"
#include "cli/validators.h"
#include "core/atomic_file.h"
#include "core/image_io.h"
#include "sim/scene_generator.h"
#include "sim/walker_scene.h"

namespace smart::cli {

void registerSceneCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("scene", "Write a generated cluttered scene (MJCF) for the head");
  auto options = std::make_shared<SceneGeneratorOptions>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("--seed", options->seed, "Random seed")->default_val(1);
  cmd->add_option("--objects", options->objects, "Number of objects (1..64)")->default_val(8);
  cmd->add_option("--min-depth", options->min_depth_m, "Nearest object distance, m")
      ->default_val(0.3);
  cmd->add_option("--max-depth", options->max_depth_m, "Farthest object distance, m")
      ->default_val(3.0);
  cmd->add_option("--cards", options->card_fraction, "Share of frontoparallel cards (0..1)")
      ->default_val(0.3)
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_flag("--busy-background", options->busy_background,
                "Lower checkered wall with sky above, checkered floor, pillars (Table 1 scenes)");
  cmd->add_flag("--one-target", options->one_target,
                "Object 1 is the Table 2 target (class \"lips\"), the others distractors");
  auto walker = std::make_shared<bool>(false);
  cmd->add_flag("--walker", *walker,
                "A walking person instead (issue 27): crossing the room 1.5-4 m away at "
                "0.5-1.5 m/s, stopping, turning and walking back past a table's tall object "
                "(the body \"person\"; the other options do not apply)");
  cmd->add_option("--out", *out, "Output MJCF file")->required()->check(outputFile());
  cmd->callback([options, out, walker] {
    if (*walker) {
      const WalkerSceneSpec w = drawWalkerScene(options->seed);
      writeWalkerScene(*out, w);
      std::cout << "wrote " << *out << " (a walking person, seed " << options->seed << ", "
                << w.walk_end_s << " s of walk)\n";
      return;
    }
    options->head_include = headIncludePathFor(*out, headModelFile());
    writeTextAtomically(*out, generateScene(*options));
    std::cout << "wrote " << *out << " (" << options->objects << " objects, seed " << options->seed
              << ")\n";
  });
}

}  // namespace smart::cli
