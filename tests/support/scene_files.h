// Test support: small MJCF scenes written to a temp folder that include the real head model,
// and one shared EGL context per test process (creating one costs ~50 ms).
#pragma once

#include <filesystem>
#include <string>

#include "sim/egl_context.h"

namespace smart::test {

// Writes <mujoco><include head/> BODY </mujoco> (BODY goes inside <worldbody>; ASSETS inside
// <asset>) into dir/name and returns its path.
std::filesystem::path writeSceneWithHead(const std::filesystem::path& dir, const std::string& name,
                                         const std::string& body, const std::string& assets = "");

EglContext& sharedGl();

}  // namespace smart::test
