// Atomic file output: content goes to a temporary file beside the target, then rename(2) replaces
// the target, so a reader never sees a half-written file and a failure leaves the old one intact.
#pragma once

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string_view>

namespace smart {

// Calls write(stream) on a temporary file next to path, flushes it and renames it onto path.
// Throws SmartError naming path when the file cannot be written; the temporary is removed.
void writeFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write);

void writeTextAtomically(const std::filesystem::path& path, std::string_view text);

}  // namespace smart
