// The subcommands of `smart`: each register* adds one subcommand and its callback to the app.
#pragma once

#include <CLI/CLI.hpp>

namespace smart::cli {

void registerRenderCommand(CLI::App& app);
void registerSceneCommand(CLI::App& app);
void registerSaliencyCommand(CLI::App& app);
void registerIcaTrainCommand(CLI::App& app);
void registerTrainCommand(CLI::App& app);
void registerHwCommand(CLI::App& app);
void registerRunCommand(CLI::App& app);
void registerEvalCommand(CLI::App& app);
void registerStereoCommand(CLI::App& app);
void registerViewCommand(CLI::App& app);
void registerConfigCommand(CLI::App& app);
void registerCalibrateCommand(CLI::App& app);
void registerSweepCommand(CLI::App& app);

}  // namespace smart::cli
