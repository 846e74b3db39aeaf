// libFuzzer harness: the ICA filter file reader (readIcaFilters) on arbitrary bytes. A file it
// accepts is also written back and read again: what the reader lets in, the writer takes.
#include <filesystem>

#include "core/error.h"
#include "fuzz_file.h"
#include "saliency/ica_filters.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path& path = smart::fuzz::writeInput(data, size, "_filters.json");
  try {
    const smart::IcaFilters f = smart::readIcaFilters(path);
    smart::writeIcaFilters(path, f);
    smart::readIcaFilters(path);
  } catch (const smart::SmartError&) {
  }
  return 0;
}
