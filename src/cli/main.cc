// smart: the one binary. Each subcommand lives in its own file (*_command.cc) as a thin layer
// over the libraries; errors from them end here as one line on stderr and exit code 1.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <iostream>

#include "cli/commands.h"
#include "cli/local_parts.h"
#include "cli/validators.h"
#include "core/error.h"
#include "core/memory_policy.h"

int main(int argc, char** argv) {
  smart::useFixedMmapThreshold();          // flat memory over long runs (core/memory_policy.h)
  smart::cli::setCommandLine(argc, argv);  // for the parts of eval vergence --jobs
  CLI::App app{"SMART: active stereo vision with a stereo saliency map (SMART-v1.0 head)", "smart"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("smart ") + SMART_VERSION);
  smart::cli::registerRenderCommand(app);
  smart::cli::registerSceneCommand(app);
  smart::cli::registerSaliencyCommand(app);
  smart::cli::registerIcaTrainCommand(app);
  smart::cli::registerTrainCommand(app);
  smart::cli::registerHwCommand(app);
  smart::cli::registerRunCommand(app);
  smart::cli::registerEvalCommand(app);
  smart::cli::registerStereoCommand(app);
  smart::cli::registerViewCommand(app);
  smart::cli::registerConfigCommand(app);
  smart::cli::registerCalibrateCommand(app);
  smart::cli::registerSweepCommand(app);
  smart::cli::requireFiniteNumbers(app);
  // A bad argument is one line too, like every other error (CLI11 adds a second one).
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return "smart: error: " + std::string(e.what()) + " (smart --help)\n";
  });
  // The libraries' log goes to stderr: stdout carries the commands' JSON.
  spdlog::set_default_logger(spdlog::stderr_color_st("smart"));
  spdlog::set_pattern("[%l] %v");
  // SMART_LOG=debug (or info, warn, ...) sets how much the libraries say on stderr.
  if (const char* level = std::getenv("SMART_LOG"))
    spdlog::set_level(spdlog::level::from_str(level));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; a bad argument exits 1 like every other error.
    return app.exit(e) == 0 ? 0 : 1;
  } catch (const smart::SmartError& e) {
    std::cerr << "smart: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "smart: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
