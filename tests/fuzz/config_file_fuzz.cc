// libFuzzer harness: the configuration file reader (loadConfig: JSON with comments, every key
// range-checked) on arbitrary bytes; an accepted configuration is written as JSON and read back.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "config/smart_config.h"
#include "core/error.h"
#include "fuzz_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path& path = smart::fuzz::writeInput(data, size, "_config.json");
  try {
    const smart::SmartConfig c = smart::loadConfig(path);
    smart::configFromJson(smart::configJson(c), "written back");
  } catch (const smart::SmartError&) {
  }
  return 0;
}
