#include "attention/memory_file.h"

#include <fmt/format.h>
#include <zlib.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/file_read.h"

namespace smart {
namespace {

static_assert(std::endian::native == std::endian::little, "memory files are little-endian");

constexpr char kMagic[8] = {'S', 'M', 'A', 'R', 'T', 'M', 'E', 'M'};
constexpr size_t kPrefixBytes = sizeof(kMagic) + 2 * sizeof(uint32_t);
constexpr uint32_t kMaxHeaderBytes = 1 << 20;

uint32_t crc32Of(const std::string& bytes, size_t length) {
  return static_cast<uint32_t>(
      ::crc32(0L, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(length)));
}

template <typename T>
void append(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

template <typename T>
T readAt(const std::string& bytes, size_t offset) {
  T value;
  std::memcpy(&value, bytes.data() + offset, sizeof(T));
  return value;
}

void appendWeights(std::string& out, const HierarchicalArt& art) {
  const auto w = art.finest().weights();
  for (int j = 0; j < w.cols(); ++j)
    out.append(reinterpret_cast<const char*>(w.col(j).data()), sizeof(float) * w.rows());
}

}  // namespace

void savePreferenceMemory(const std::filesystem::path& path, const PreferenceMemory& memory) {
  const FuzzyArtParams& art = memory.artParams();
  const nlohmann::json header = {
      {"layout",
       {{"maps", memory.layout().map_names},
        {"side", memory.layout().side},
        {"values",
         "float32 in [0,1], complement-coded [a, 1-a], maps one after the other, rows top first"}}},
      {"art",
       {{"choice_alpha", art.choice_alpha},
        {"vigilance", art.vigilance},
        {"learning_rate", art.learning_rate},
        {"levels", memory.preferred().levels()}}},
      {"gain",
       {{"reinforcement", memory.gainParams().reinforcement},
        {"inhibition", memory.gainParams().inhibition},
        {"preference_margin", memory.gainParams().preference_margin},
        {"recognition_vigilance", memory.gainParams().recognition_vigilance}}},
      {"categories",
       {{"preferred", memory.preferred().categoryCount()},
        {"refused", memory.refused().categoryCount()}}}};
  const std::string header_text = header.dump();
  std::string bytes(kMagic, sizeof(kMagic));
  append(bytes, kMemoryFileVersion);
  append(bytes, static_cast<uint32_t>(header_text.size()));
  bytes += header_text;
  appendWeights(bytes, memory.preferred());
  appendWeights(bytes, memory.refused());
  append(bytes, crc32Of(bytes, bytes.size()));
  writeFileAtomically(path, [&](std::ostream& out) {
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  });
}

PreferenceMemory loadPreferenceMemory(const std::filesystem::path& path,
                                      const FeatureLayout& expected_layout) {
  const std::string name = path.string();
  const std::string bytes = readFileBytes(path, "memory file");
  require(bytes.size() >= sizeof(kMagic) && std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) == 0,
          name + ": not a SMART memory file (bytes 0-7 are not \"SMARTMEM\")");
  require(
      bytes.size() >= kPrefixBytes + sizeof(uint32_t),
      name + ": truncated: " + std::to_string(bytes.size()) + " bytes, shorter than the prefix");
  const auto version = readAt<uint32_t>(bytes, 8);
  require(version == kMemoryFileVersion, name + ": memory file version " + std::to_string(version) +
                                             " (byte 8), this build reads version " +
                                             std::to_string(kMemoryFileVersion));
  const auto header_bytes = readAt<uint32_t>(bytes, 12);
  require(header_bytes <= kMaxHeaderBytes && kPrefixBytes + header_bytes + 4 <= bytes.size(),
          name + ": truncated or corrupt: header length " + std::to_string(header_bytes) +
              " (byte 12) does not fit in " + std::to_string(bytes.size()) + " bytes");
  const size_t body_end = bytes.size() - sizeof(uint32_t);
  const auto stored_crc = readAt<uint32_t>(bytes, body_end);
  const uint32_t actual_crc = crc32Of(bytes, body_end);
  // The checksum comes before the header is parsed: a corrupt or truncated file says so plainly.
  require(stored_crc == actual_crc, name + ": corrupt or truncated: CRC-32 at byte " +
                                        std::to_string(body_end) + " does not match the content (" +
                                        std::to_string(bytes.size()) + " bytes)");

  nlohmann::json header;
  FeatureLayout layout;
  FuzzyArtParams art;
  PreferenceGainParams gain;
  int preferred_count = 0, refused_count = 0, levels = 0;
  try {
    header = nlohmann::json::parse(bytes.substr(kPrefixBytes, header_bytes));
    layout.map_names = header.at("layout").at("maps").get<std::vector<std::string>>();
    layout.side = header.at("layout").at("side").get<int>();
    art.choice_alpha = header.at("art").at("choice_alpha").get<double>();
    art.vigilance = header.at("art").at("vigilance").get<double>();
    art.learning_rate = header.at("art").at("learning_rate").get<double>();
    levels = header.at("art").at("levels").get<int>();
    gain.reinforcement = header.at("gain").at("reinforcement").get<double>();
    gain.inhibition = header.at("gain").at("inhibition").get<double>();
    // Files written before the margin existed have none: they get this build's default.
    gain.preference_margin = header.at("gain").value("preference_margin", gain.preference_margin);
    gain.recognition_vigilance = header.at("gain").at("recognition_vigilance").get<double>();
    preferred_count = header.at("categories").at("preferred").get<int>();
    refused_count = header.at("categories").at("refused").get<int>();
  } catch (const nlohmann::json::exception& e) {
    throw SmartError(name + ": bad header (bytes " + std::to_string(kPrefixBytes) + "-" +
                     std::to_string(kPrefixBytes + header_bytes) + "): " + e.what());
  }
  require(layout == expected_layout, name + ": memory of feature layout " + layout.describe() +
                                         ", this build's feature layout is " +
                                         expected_layout.describe());
  require(levels == HierarchicalArt::kDefaultLevels,
          name + ": memory of " + std::to_string(levels) + " hierarchy levels, expected " +
              std::to_string(HierarchicalArt::kDefaultLevels));
  require(preferred_count >= 0 && refused_count >= 0, name + ": negative category count in header");
  // Every parameter the memory works with is finite and in its range, named by its header field.
  const auto check = [&](double v, double lo, double hi, const char* field) {
    requireFiniteIn(v, lo, hi, name, field);
  };
  check(art.choice_alpha, 1e-12, 1e6, "header art.choice_alpha");
  check(art.vigilance, 0, 1, "header art.vigilance");
  check(art.learning_rate, 1e-12, 1, "header art.learning_rate");
  check(gain.reinforcement, 0, 1e6, "header gain.reinforcement");
  check(gain.inhibition, 0, 1, "header gain.inhibition");
  check(gain.preference_margin, 0, 0.999999, "header gain.preference_margin");
  check(gain.recognition_vigilance, -1, 1, "header gain.recognition_vigilance");
  std::optional<PreferenceMemory> built;
  try {
    built.emplace(layout, art, gain);
  } catch (const SmartError& e) {
    throw SmartError(name + ": header: " + e.what());
  }
  PreferenceMemory& memory = *built;
  const size_t coded = 2 * static_cast<size_t>(layout.shape().size());
  const size_t expected_size =
      kPrefixBytes + header_bytes +
      (size_t(preferred_count) + size_t(refused_count)) * coded * sizeof(float) + 4;
  require(bytes.size() == expected_size,
          name + ": " + std::to_string(bytes.size()) + " bytes, the header's " +
              std::to_string(preferred_count) + " + " + std::to_string(refused_count) +
              " categories need " + std::to_string(expected_size));
  size_t offset = kPrefixBytes + header_bytes;
  Eigen::VectorXf w(coded);
  for (auto [s, count] : {std::pair{Supervision::Prefer, preferred_count},
                          std::pair{Supervision::Refuse, refused_count}}) {
    HierarchicalArt& art_memory = memory.memoryFor(s);
    art_memory.reserve(count);
    for (int j = 0; j < count; ++j, offset += coded * sizeof(float)) {
      std::memcpy(w.data(), bytes.data() + offset, coded * sizeof(float));
      for (size_t k = 0; k < coded; ++k)
        require(std::isfinite(w[k]) && w[k] >= 0 && w[k] <= 1,
                fmt::format("{}: category weight at byte {} is {}, expected a number in [0, 1]",
                            name, offset + k * sizeof(float), w[k]));
      try {
        art_memory.commitWeights(w);
      } catch (const SmartError& e) {
        throw SmartError(name + ": category at byte " + std::to_string(offset) + ": " + e.what());
      }
    }
  }
  return std::move(memory);
}

PreferenceMemory loadOrCreatePreferenceMemory(const std::filesystem::path& path,
                                              const FeatureLayout& layout,
                                              const FuzzyArtParams& art) {
  // An existing memory is read first: a bad file stops training before anything is written.
  if (std::filesystem::exists(path)) return loadPreferenceMemory(path, layout);
  return PreferenceMemory(layout, art);
}

}  // namespace smart
