// MuJoCo's error hooks: the default handler prints, waits for Enter and exits. These route
// mju_error to a SmartError exception and collect warnings, so library code never aborts.
#pragma once

#include <string>
#include <vector>

namespace smart {

// Installs the hooks once per process; safe to call from every constructor that uses MuJoCo.
void installMujocoErrorHooks();

// Warnings MuJoCo reported since the last call (and clears them).
std::vector<std::string> takeMujocoWarnings();

}  // namespace smart
