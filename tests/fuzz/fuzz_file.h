// Fuzz harness support: each input is written to one file in the temporary folder (the readers
// take a path) and handed to the reader under test; a SmartError is the expected outcome of a
// bad file, anything else (a crash, a sanitizer report, another exception) is a finding.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace smart::fuzz {

// The file this process's inputs are written to (one per process: parallel fuzzers do not
// collide).
inline const std::filesystem::path& inputPath(const char* suffix) {
  static const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                            ("smart_fuzz_" + std::to_string(::getpid()) + suffix);
  return path;
}

inline const std::filesystem::path& writeInput(const uint8_t* data, size_t size,
                                               const char* suffix) {
  const std::filesystem::path& path = inputPath(suffix);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return path;
}

}  // namespace smart::fuzz
