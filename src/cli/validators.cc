#include "cli/validators.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "core/atomic_file.h"
#include "core/error.h"

namespace smart::cli {
namespace {

// The whole text read as a number, or nothing.
bool parsesAsNumber(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return false;
  if (errno == ERANGE && std::abs(value) > 1) value = HUGE_VAL;  // overflow: 1e999
  return true;
}

void addFiniteCheck(CLI::App& app) {
  static const CLI::Validator finite(
      [](std::string& text) -> std::string {
        double v = 0;
        if (parsesAsNumber(text, v) && !std::isfinite(v)) return text + " is not a finite number";
        return {};
      },
      "", "FINITE");
  const auto all_options = [](CLI::Option*) { return true; };
  for (CLI::Option* option : app.get_options(all_options))
    if (option->get_type_size_max() > 0 && option->get_items_expected_max() > 0)
      option->check(finite);
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) addFiniteCheck(*sub);
}

// A validator from one of core/atomic_file.h's output checks: its SmartError is CLI11's message.
CLI::Validator pathCheck(void (*check)(const std::filesystem::path&, std::string_view),
                         const char* name) {
  return CLI::Validator(
      [check](std::string& path) -> std::string {
        try {
          check(path, "");
        } catch (const SmartError& e) {
          return e.what();
        }
        return {};
      },
      "", name);
}

}  // namespace

void requireFiniteNumbers(CLI::App& app) { addFiniteCheck(app); }

CLI::Validator atLeast(long min) {
  return CLI::Validator(
      [min](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const long v = std::strtol(text.c_str(), &end, 10);
        if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE)
          return "expected an integer, got " + text;
        if (v < min) return "must be at least " + std::to_string(min) + ", got " + text;
        return {};
      },
      "", "AT_LEAST");
}

CLI::Validator outputFile() { return pathCheck(checkOutputFile, "OUTPUT_FILE"); }

CLI::Validator outputFolder() { return pathCheck(checkOutputFolder, "OUTPUT_FOLDER"); }

}  // namespace smart::cli
