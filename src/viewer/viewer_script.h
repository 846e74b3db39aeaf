// The viewer's script: what a person would do with the keys, written down, for demos and tests
// under Xvfb. Items separated by ';': step [N], reset, overlays, prefer, refuse, camera,
// screenshot FILE, answer TEXT (to the --speak question, as if typed), quit.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "viewer/viewer_window.h"

namespace smart {

struct ScriptItem {
  ViewerAction action = ViewerAction::Step;
  int repeat = 1;                    // step N
  std::filesystem::path screenshot;  // screenshot FILE
  std::string answer;                // answer TEXT
};

// Throws SmartError naming the item that is not one of the above.
std::vector<ScriptItem> parseViewerScript(const std::string& text);

}  // namespace smart
