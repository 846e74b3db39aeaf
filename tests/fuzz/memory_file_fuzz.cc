// libFuzzer harness: the memory file reader (loadPreferenceMemory) on arbitrary bytes, with the
// default feature layout a default-built memory has. The CRC-32 stops most mutations early, so
// the corpus holds files whose CRC is right and whose header or weights are wrong
// (tests/fuzz/corpus/memory); an accepted file is saved and loaded again.
#include <filesystem>

#include "attention/memory_file.h"
#include "core/error.h"
#include "fuzz_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path& path = smart::fuzz::writeInput(data, size, "_memory.art");
  try {
    const smart::PreferenceMemory memory = smart::loadPreferenceMemory(path, {});
    smart::savePreferenceMemory(path, memory);
    smart::loadPreferenceMemory(path, {});
  } catch (const smart::SmartError&) {
  }
  return 0;
}
