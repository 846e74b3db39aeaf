// The preference memory file: both fuzzy ART memories, their parameters and the feature layout
// they were learned on. Versioned, CRC-32 checked, written atomically (temporary + rename).
#pragma once

#include <cstdint>
#include <filesystem>

#include "attention/preference_memory.h"

namespace smart {

// Layout, little-endian:
//   "SMARTMEM" | uint32 version | uint32 n | n bytes of JSON header (layout, parameters,
//   category counts) | float32 finest weights, preferred then refused, one category after the
//   other (2 * maps * side * side each, complement-coded) | uint32 CRC-32 of all bytes before it.
inline constexpr uint32_t kMemoryFileVersion = 1;

void savePreferenceMemory(const std::filesystem::path& path, const PreferenceMemory& memory);

// Throws SmartError naming the file and what is wrong when it is not a memory file, has another
// version, is truncated or corrupt (checksum), or holds a memory of another feature layout than
// expected_layout. The file is only read.
PreferenceMemory loadPreferenceMemory(const std::filesystem::path& path,
                                      const FeatureLayout& expected_layout);

// The memory in path when the file exists (as loadPreferenceMemory, errors included), else a new
// empty one with the saliency stage's layout and art: what training goes on from.
PreferenceMemory loadOrCreatePreferenceMemory(const std::filesystem::path& path,
                                              const FeatureLayout& layout,
                                              const FuzzyArtParams& art = kPreferenceArtDefaults);

}  // namespace smart
