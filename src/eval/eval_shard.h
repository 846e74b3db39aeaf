// EvalShard: the K-th of N deterministic parts of an evaluation's work (`--shard K/N`), items
// dealt round-robin so that each part gets hand-made and generated scenes alike.
#pragma once

#include <string>
#include <string_view>

namespace smart {

struct EvalShard {
  int index = 0, count = 1;  // K and N; 0/1 is the whole work
  bool whole() const { return count == 1; }
  // Item i of the work (0-based, in the work's order) belongs to this part.
  bool owns(int item) const { return item % count == index; }
  // How many of a work's `items` this part owns.
  int share(int items) const { return items > index ? (items - index + count - 1) / count : 0; }
  std::string label() const;  // "K/N"
};

// "K/N" with 0 <= K < N and 1 <= N <= 100000; throws SmartError naming `text` otherwise.
EvalShard parseShard(std::string_view text);

}  // namespace smart
