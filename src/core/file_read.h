// Whole-file input that names the file in every failure: a missing path, a folder or a device
// where a file was expected, a read error; and finite-number checks for values read from files.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace smart {

// The bytes of a regular file (a symlink to one is followed). what says what the file should be
// ("memory file"); a path that is missing, a folder or not a regular file, or a file larger than
// max_bytes, throws SmartError naming the path and what it is instead.
std::string readFileBytes(const std::filesystem::path& path, std::string_view what,
                          std::size_t max_bytes = std::size_t{1} << 31);

// Throws SmartError "where: field is VALUE, expected a finite number in [lo, hi]" unless value is
// finite and within [lo, hi]. Returns value.
double requireFiniteIn(double value, double lo, double hi, const std::string& where,
                       const std::string& field);

}  // namespace smart
