// Where a program is: the first executable of that name in the folders of $PATH, as a shell
// would run it. For optional helpers (espeak-ng, Xvfb) whose absence is reported, not fatal.
#pragma once

#include <filesystem>
#include <string>

namespace smart {

// Empty when no folder of $PATH holds an executable name.
std::filesystem::path findProgram(const std::string& name);

}  // namespace smart
