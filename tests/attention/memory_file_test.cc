// The memory file: round trip, training again adds, and every kind of bad file is refused and
// left as it was.
#include "attention/memory_file.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include "attention/synthetic_patches.h"
#include "core/error.h"

namespace smart {
namespace {

namespace fs = std::filesystem;
using testing::PatchSampler;

std::string readBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

// Re-seals an edited file: the CRC-32 of everything before it, so only the value check can refuse.
std::string withValidCrc(std::string bytes) {
  const uint32_t crc = static_cast<uint32_t>(::crc32(
      0L, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(bytes.size() - 4)));
  std::memcpy(bytes.data() + bytes.size() - 4, &crc, 4);
  return bytes;
}

class MemoryFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("smart_memory_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (int p = 0; p < 6; ++p) prototypes_.push_back(sampler_.smooth());
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Prefers prototypes [first, first + 3), refuses the others of the six.
  void train(PreferenceMemory& memory, int copies) {
    for (int c = 0; c < copies; ++c)
      for (int p = 0; p < 6; ++p)
        memory.train(sampler_.noisyCopy(prototypes_[p], 0.04),
                     p < 3 ? Supervision::Prefer : Supervision::Refuse);
  }

  // Expects loading to fail with a message containing `what`, and the file to be unchanged.
  void expectRefused(const fs::path& file, const std::string& what,
                     const FeatureLayout& layout = {}) {
    const std::string before = readBytes(file);
    try {
      loadPreferenceMemory(file, layout);
      ADD_FAILURE() << "loaded a bad file, expected an error about " << what;
    } catch (const SmartError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << "names the file";
    }
    EXPECT_EQ(readBytes(file), before);
  }

  fs::path dir_;
  PatchSampler sampler_{31};
  std::vector<Eigen::VectorXf> prototypes_;
};

TEST_F(MemoryFileTest, RoundTripKeepsWeightsParametersAndVerdicts) {
  PreferenceMemory memory({}, {.choice_alpha = 0.01, .vigilance = 0.82, .learning_rate = 0.7},
                          {.reinforcement = 2.5, .inhibition = 0.8, .preference_margin = 0.3});
  train(memory, 3);
  const fs::path file = dir_ / "memory.art";
  savePreferenceMemory(file, memory);
  const PreferenceMemory loaded = loadPreferenceMemory(file, {});
  EXPECT_EQ(loaded.artParams().vigilance, 0.82);
  EXPECT_EQ(loaded.artParams().learning_rate, 0.7);
  EXPECT_EQ(loaded.artParams().choice_alpha, 0.01);
  EXPECT_EQ(loaded.gainParams().reinforcement, 2.5);
  EXPECT_EQ(loaded.gainParams().inhibition, 0.8);
  EXPECT_EQ(loaded.gainParams().preference_margin, 0.3);
  ASSERT_EQ(loaded.preferred().categoryCount(), memory.preferred().categoryCount());
  ASSERT_EQ(loaded.refused().categoryCount(), memory.refused().categoryCount());
  EXPECT_EQ(loaded.preferred().finest().weights(), memory.preferred().finest().weights());
  EXPECT_EQ(loaded.refused().finest().weights(), memory.refused().finest().weights());
  auto b1 = memory.makeBuffers(), b2 = loaded.makeBuffers();
  for (int k = 0; k < 12; ++k) {
    const Eigen::VectorXf q = sampler_.noisyCopy(prototypes_[k % 6], 0.04);
    EXPECT_EQ(memory.gain(memory.judge(q, b1)), loaded.gain(loaded.judge(q, b2)));
  }
  EXPECT_FALSE(fs::exists(dir_ / ".memory.art.tmp")) << "no temporary left behind";
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(MemoryFileTest, TrainingAgainAddsAndKeepsOldPatterns) {
  const fs::path file = dir_ / "memory.art";
  PreferenceMemory first;
  train(first, 2);
  savePreferenceMemory(file, first);
  const int preferred_before = first.preferred().categoryCount();

  PreferenceMemory again = loadPreferenceMemory(file, {});
  const Eigen::VectorXf new_liked = sampler_.smooth();
  for (int c = 0; c < 3; ++c) again.train(sampler_.noisyCopy(new_liked, 0.04), Supervision::Prefer);
  savePreferenceMemory(file, again);

  const PreferenceMemory final_memory = loadPreferenceMemory(file, {});
  EXPECT_GT(final_memory.preferred().categoryCount(), preferred_before);
  auto buffers = final_memory.makeBuffers();
  EXPECT_TRUE(
      final_memory.judge(sampler_.noisyCopy(new_liked, 0.04), buffers).preferred.resonated());
  for (int p = 0; p < 6; ++p) {
    const PreferenceVerdict v =
        final_memory.judge(sampler_.noisyCopy(prototypes_[p], 0.04), buffers);
    EXPECT_TRUE(p < 3 ? v.preferred.resonated() : v.refused.resonated()) << "prototype " << p;
  }
}

TEST_F(MemoryFileTest, RefusesAnotherFeatureLayout) {
  PreferenceMemory memory;
  train(memory, 1);
  const fs::path file = dir_ / "memory.art";
  savePreferenceMemory(file, memory);
  expectRefused(file, "feature layout I,O,S,C 32x32", FeatureLayout{{"I", "C", "O", "S"}, 32});
  expectRefused(file, "this build's feature layout is I,O,S,C 16x16",
                FeatureLayout{{"I", "O", "S", "C"}, 16});
}

TEST_F(MemoryFileTest, RefusesCorruptTruncatedWrongVersionAndForeignFiles) {
  PreferenceMemory memory;
  train(memory, 1);
  const fs::path good = dir_ / "good.art";
  savePreferenceMemory(good, memory);
  const std::string bytes = readBytes(good);

  std::string corrupt = bytes;
  corrupt[bytes.size() / 2] ^= 0x40;  // one bit in the weights
  writeBytes(dir_ / "corrupt.art", corrupt);
  expectRefused(dir_ / "corrupt.art", "CRC-32");

  writeBytes(dir_ / "truncated.art", bytes.substr(0, bytes.size() - 1000));
  expectRefused(dir_ / "truncated.art", "truncated");
  writeBytes(dir_ / "stub.art", bytes.substr(0, 10));
  expectRefused(dir_ / "stub.art", "truncated");

  // Version 2 with a valid checksum: the version check itself must refuse it.
  std::string v2 = bytes;
  v2[8] = 2;
  writeBytes(dir_ / "v2.art", withValidCrc(v2));
  expectRefused(dir_ / "v2.art", "version 2");

  writeBytes(dir_ / "text.art", "preferred: mug\n");
  expectRefused(dir_ / "text.art", "not a SMART memory file");

  EXPECT_THROW(loadPreferenceMemory(dir_ / "missing.art", {}), SmartError);
  EXPECT_NO_THROW(loadPreferenceMemory(good, {}));
}

// Replaces the header's text `from` by `to` of the same length (the header length stays right).
std::string editedHeader(std::string bytes, const std::string& from, const std::string& to) {
  EXPECT_EQ(from.size(), to.size());
  const size_t at = bytes.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) bytes.replace(at, from.size(), to);
  return withValidCrc(bytes);
}

TEST_F(MemoryFileTest, RefusesParametersAndWeightsOutOfRangeNamingTheFileAndField) {
  PreferenceMemory memory;
  train(memory, 1);
  const fs::path good = dir_ / "good.art";
  savePreferenceMemory(good, memory);
  const std::string bytes = readBytes(good);
  const size_t at = bytes.find("\"vigilance\":");
  ASSERT_NE(at, std::string::npos);
  const size_t end = bytes.find_first_of(",}", at);
  const std::string field = bytes.substr(at, end - at);  // "vigilance":0.97
  std::string five = "\"vigilance\":5";
  five.resize(field.size(), ' ');  // JSON allows the trailing blanks
  writeBytes(dir_ / "vigilance5.art", editedHeader(bytes, field, five));
  expectRefused(dir_ / "vigilance5.art", "art.vigilance");

  // One weight NaN: the bytes are right, the value is not.
  std::string nan_weight = bytes;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(nan_weight.data() + nan_weight.size() - 8, &nan, 4);
  writeBytes(dir_ / "nan.art", withValidCrc(nan_weight));
  expectRefused(dir_ / "nan.art", "category weight at byte");

  // A folder where the file should be: named, not "basic_filebuf::underflow".
  fs::create_directories(dir_ / "folder.art");
  try {
    loadPreferenceMemory(dir_ / "folder.art", {});
    ADD_FAILURE() << "loaded a folder";
  } catch (const SmartError& e) {
    EXPECT_NE(std::string(e.what()).find("folder.art: is a folder"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace smart
