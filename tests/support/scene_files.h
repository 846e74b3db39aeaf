// Test support: small MJCF scenes written to a temp folder that include the real head model.
#pragma once

#include <filesystem>
#include <string>


namespace smart::test {

// Writes <mujoco><include head/> BODY </mujoco> (BODY goes inside <worldbody>; ASSETS inside
// <asset>) into dir/name and returns its path.
std::filesystem::path writeSceneWithHead(const std::filesystem::path& dir, const std::string& name,
                                         const std::string& body, const std::string& assets = "");

}  // namespace smart::test
