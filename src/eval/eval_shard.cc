#include "eval/eval_shard.h"

#include <fmt/format.h>

#include <charconv>

#include "core/error.h"

namespace smart {
namespace {

bool parseWhole(std::string_view s, int& out) {
  if (s.empty() || s.size() > 6) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size();
}

}  // namespace

std::string EvalShard::label() const { return fmt::format("{}/{}", index, count); }

EvalShard parseShard(std::string_view text) {
  const size_t slash = text.find('/');
  EvalShard s;
  if (slash == std::string_view::npos || !parseWhole(text.substr(0, slash), s.index) ||
      !parseWhole(text.substr(slash + 1), s.count))
    throw SmartError(
        fmt::format("--shard {}: expected K/N, two whole numbers (0/4 is the first "
                    "of 4 parts)",
                    text));
  if (s.count < 1 || s.count > 100000)
    throw SmartError(fmt::format("--shard {}: N must be in [1, 100000]", text));
  if (s.index < 0 || s.index >= s.count)
    throw SmartError(fmt::format("--shard {}: K must be in [0, {}] (parts are counted from 0)",
                                 text, s.count - 1));
  return s;
}

}  // namespace smart
