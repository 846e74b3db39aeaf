#include "core/code_identity.h"

#include <fmt/format.h>

#include <cstdint>
#include <fstream>
#include <vector>

namespace smart {

const std::string& codeIdentity() {
  static const std::string identity = [] {
    std::ifstream in("/proc/self/exe", std::ios::binary);
    if (!in) return std::string("unknown");
    uint64_t hash = 0xcbf29ce484222325ull;  // FNV-1a, 64 bits
    std::vector<char> buffer(1 << 16);
    while (in.read(buffer.data(), static_cast<std::streamsize>(buffer.size())) || in.gcount() > 0) {
      for (std::streamsize i = 0; i < in.gcount(); ++i) {
        hash ^= static_cast<unsigned char>(buffer[i]);
        hash *= 0x100000001b3ull;
      }
      if (!in) break;
    }
    return fmt::format("fnv1a64:{:016x}", hash);
  }();
  return identity;
}

}  // namespace smart
