#include "core/code_identity.h"

#include <fmt/format.h>

#include <cstdint>
#include <fstream>
#include <vector>

namespace smart {
namespace {

constexpr uint64_t kFnvOffset = 0xcbf29ce484222325ull, kFnvPrime = 0x100000001b3ull;  // 64 bits

uint64_t fnv1a(uint64_t hash, const char* bytes, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    hash ^= static_cast<unsigned char>(bytes[i]);
    hash *= kFnvPrime;
  }
  return hash;
}

}  // namespace

std::string contentHash(std::string_view bytes) {
  return fmt::format("fnv1a64:{:016x}", fnv1a(kFnvOffset, bytes.data(), bytes.size()));
}

const std::string& codeIdentity() {
  static const std::string identity = [] {
    std::ifstream in("/proc/self/exe", std::ios::binary);
    if (!in) return std::string("unknown");
    uint64_t hash = kFnvOffset;
    std::vector<char> buffer(1 << 16);
    while (in.read(buffer.data(), static_cast<std::streamsize>(buffer.size())) || in.gcount() > 0) {
      hash = fnv1a(hash, buffer.data(), static_cast<size_t>(in.gcount()));
      if (!in) break;
    }
    return fmt::format("fnv1a64:{:016x}", hash);
  }();
  return identity;
}

}  // namespace smart
