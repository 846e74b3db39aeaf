#include "viewer/viewer_script.h"

#include <sstream>

#include "core/error.h"

namespace smart {

std::vector<ScriptItem> parseViewerScript(const std::string& text) {
  std::vector<ScriptItem> items;
  std::stringstream all(text);
  std::string item;
  while (std::getline(all, item, ';')) {
    std::stringstream words(item);
    std::string verb, arg, extra;
    if (!(words >> verb)) continue;
    words >> arg;
    const bool surplus = static_cast<bool>(words >> extra);
    const auto bad = [&](const std::string& why) {
      return SmartError("--script: item '" + item + "': " + why +
                        " (items: step [N], reset, overlays, prefer, refuse, camera, "
                        "screenshot FILE, answer TEXT, quit)");
    };
    if (surplus) throw bad("too many words");
    ScriptItem s;
    if (verb == "step") {
      s.action = ViewerAction::Step;
      if (!arg.empty()) {
        size_t used = 0;
        try {
          s.repeat = std::stoi(arg, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != arg.size() || s.repeat < 1) throw bad("N must be a positive whole number");
      }
    } else if (verb == "screenshot") {
      if (arg.empty()) throw bad("screenshot needs a FILE");
      s.action = ViewerAction::Screenshot;
      s.screenshot = arg;
    } else if (verb == "answer") {
      if (arg.empty()) throw bad("answer needs a TEXT");
      s.action = ViewerAction::Answer;
      s.answer = arg;
    } else {
      if (!arg.empty()) throw bad("'" + verb + "' takes no argument");
      if (verb == "reset")
        s.action = ViewerAction::Reset;
      else if (verb == "overlays")
        s.action = ViewerAction::ToggleOverlays;
      else if (verb == "prefer")
        s.action = ViewerAction::Prefer;
      else if (verb == "refuse")
        s.action = ViewerAction::Refuse;
      else if (verb == "camera")
        s.action = ViewerAction::ResetCamera;
      else if (verb == "quit")
        s.action = ViewerAction::Quit;
      else
        throw bad("unknown item");
    }
    items.push_back(s);
  }
  return items;
}

}  // namespace smart
