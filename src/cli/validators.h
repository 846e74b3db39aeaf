// Checks of command-line values that CLI11's own do not make: every number given is finite (a
// Range lets nan through), counts have a lower bound with a plain message, outputs are writable.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace smart::cli {

// Adds to every option of app and its subcommands that takes a value a check that a value
// written as a number ("nan", "inf", "1e999", "-3.5") is finite. Call after registering.
void requireFiniteNumbers(CLI::App& app);

// An integer at least min: "--fixations: must be at least 1, got -3".
CLI::Validator atLeast(long min);

// The path can be written as a file (outputTarget and its folder: core/atomic_file.h), or as a
// folder of outputs; checked while the arguments are parsed, before any work.
CLI::Validator outputFile();
CLI::Validator outputFolder();

}  // namespace smart::cli
