// Fuzz harness support: each input is written to one file in a memory-backed folder (the readers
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

// Where inputs are written: /dev/shm (tmpfs) when it is a writable folder, else the temporary
// folder. Each input is written, renamed over by the reader's save and read again; on a disk that
// is busy with a build, ext4 flushes a file replaced by rename, and a run of 60000 inputs took
// over 180 s in CI instead of 14 s.
inline std::filesystem::path inputFolder() {
  std::error_code ec;
  if (std::filesystem::is_directory("/dev/shm", ec) && ::access("/dev/shm", W_OK) == 0)
    return "/dev/shm";
  return std::filesystem::temp_directory_path();
}

// The file this process's inputs are written to (one per process: parallel fuzzers do not
// collide).
inline const std::filesystem::path& inputPath(const char* suffix) {
  static const std::filesystem::path path =
      inputFolder() / ("smart_fuzz_" + std::to_string(::getpid()) + suffix);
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
