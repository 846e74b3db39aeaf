#include "head/head_joints.h"

#include <charconv>
#include <string>
#include <vector>

#include "core/error.h"

namespace smart {
namespace {

double parseNumber(std::string_view s, std::string_view what) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  double value = 0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty())
    throw SmartError("joints: '" + std::string(s) + "' for " + std::string(what) +
                     " is not a number (radians)");
  return value;
}

std::vector<std::string_view> splitComma(std::string_view text) {
  std::vector<std::string_view> parts;
  size_t start = 0;
  while (true) {
    size_t comma = text.find(',', start);
    parts.push_back(text.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return parts;
}

}  // namespace

std::string headJointNameList() {
  std::string out;
  for (auto n : kHeadJointNames) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

JointVector parseJointVector(std::string_view text) {
  JointVector q = JointVector::Zero();
  const auto parts = splitComma(text);
  const bool named = text.find('=') != std::string_view::npos;
  if (!named) {
    require(parts.size() == kHeadJointCount,
            "joints: expected 4 comma-separated angles (" + headJointNameList() + "), got " +
                std::to_string(parts.size()) + " in '" + std::string(text) + "'");
    for (int i = 0; i < kHeadJointCount; ++i) q[i] = parseNumber(parts[i], kHeadJointNames[i]);
    return q;
  }
  for (std::string_view part : parts) {
    const size_t eq = part.find('=');
    require(eq != std::string_view::npos,
            "joints: '" + std::string(part) + "' is not name=radians");
    std::string_view name = part.substr(0, eq);
    while (!name.empty() && name.front() == ' ') name.remove_prefix(1);
    while (!name.empty() && name.back() == ' ') name.remove_suffix(1);
    const auto joint = headJointFromName(name);
    require(joint.has_value(), "joints: unknown joint '" + std::string(name) + "' (the head has " +
                                   headJointNameList() + ")");
    q[static_cast<int>(*joint)] = parseNumber(part.substr(eq + 1), name);
  }
  return q;
}

}  // namespace smart
