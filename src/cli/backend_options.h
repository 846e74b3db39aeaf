// The command-line options of a head backend, shared by the subcommands that drive a head
// (`smart run`, `smart view`); the backend itself is made by src/backends (makeBackend).
#pragma once

#include <CLI/CLI.hpp>

#include "backends/backend_factory.h"

namespace smart {

// Adds --backend, --scene, --width, --height, --baseline, --realtime, --port, --baud, --cameras,
// --calibration.
void addBackendOptions(CLI::App& cmd, BackendOptions& options);

}  // namespace smart
