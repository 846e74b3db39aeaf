// The five-level hierarchy (Fig. 7) against the flat fuzzy ART: same decisions, less work.
#include "attention/hierarchical_art.h"

#include <gtest/gtest.h>

#include <vector>

#include "attention/synthetic_patches.h"
#include "core/error.h"

namespace smart {
namespace {

using testing::PatchSampler;

TEST(AveragePool, HalvesEachMapByBlockMeans) {
  // Two maps of 4x4: map 0 counts 0..15, map 1 is constant.
  std::vector<float> in(32, 0.5f);
  for (int i = 0; i < 16; ++i) in[i] = static_cast<float>(i);
  std::vector<float> out(8);
  averagePool2x2(in.data(), 2, 4, out.data());
  EXPECT_FLOAT_EQ(out[0], (0 + 1 + 4 + 5) / 4.0f);
  EXPECT_FLOAT_EQ(out[1], (2 + 3 + 6 + 7) / 4.0f);
  EXPECT_FLOAT_EQ(out[3], (10 + 11 + 14 + 15) / 4.0f);
  for (int i = 4; i < 8; ++i) EXPECT_FLOAT_EQ(out[i], 0.5f);
}

TEST(HierarchicalArt, HasFiveLevelsFrom32DownTo2) {
  HierarchicalArt art(PatchShape{4, 32}, {});
  ASSERT_EQ(art.levels(), 5);
  EXPECT_EQ(art.sideAt(0), 32);
  EXPECT_EQ(art.sideAt(4), 2);
  EXPECT_THROW(HierarchicalArt(PatchShape{4, 24}, {}), SmartError);  // 24 halves only 3 times
}

TEST(HierarchicalArt, EveryLevelIsComplementCoded) {
  HierarchicalArt art(PatchShape{4, 32}, {});
  PatchSampler sampler(11);
  auto buffers = art.makeBuffers();
  art.encode(sampler.uniform(), buffers);
  for (int l = 0; l < art.levels(); ++l) {
    const int m = 4 * art.sideAt(l) * art.sideAt(l);
    EXPECT_NEAR(buffers.coded[l].sum(), m, 1e-3) << "level " << l;
  }
}

// The criterion: the same resonance decision as the flat network on random data at least
// 99% of the time. Both networks learn the same sequence (flat from its own search, hierarchy from
// its own), then answer fresh queries; mixed vigilances and data give many near-threshold cases.
TEST(HierarchicalArt, SameResonanceAsTheFlatNetworkOnRandomData) {
  int queries = 0, same_decision = 0, same_category = 0, resonances = 0;
  for (double rho : {0.6, 0.75, 0.9}) {
    const FuzzyArtParams params{.choice_alpha = 0.001, .vigilance = rho, .learning_rate = 0.5};
    HierarchicalArt hierarchy(PatchShape{4, 32}, params);
    FuzzyArt flat(4 * 32 * 32, params);
    PatchSampler sampler(static_cast<uint64_t>(rho * 1000));
    std::vector<Eigen::VectorXf> prototypes;
    for (int p = 0; p < 15; ++p) prototypes.push_back(sampler.smooth());
    auto draw = [&](int k) {
      if (k % 3 == 0) return sampler.uniform();
      if (k % 3 == 1) return sampler.smooth();
      return sampler.noisyCopy(prototypes[k % prototypes.size()], 0.08);
    };
    Eigen::VectorXf x(2 * 4 * 32 * 32);
    for (int k = 0; k < 150; ++k) {
      const Eigen::VectorXf patch = draw(k);
      complementCode(patch, x);
      const Resonance f = flat.learn(x), h = hierarchy.learn(patch);
      ASSERT_EQ(f.category, h.category) << "training diverged at pattern " << k;
    }
    EXPECT_TRUE(flat.weights().isApprox(hierarchy.finest().weights()));
    auto buffers = hierarchy.makeBuffers();
    for (int k = 0; k < 400; ++k) {
      const Eigen::VectorXf patch = draw(k);
      complementCode(patch, x);
      const Resonance f = flat.classify(x), h = hierarchy.classify(patch, buffers);
      ++queries;
      same_decision += f.resonated() == h.resonated();
      same_category += f.category == h.category;
      resonances += f.resonated();
    }
  }
  RecordProperty("agreement", std::to_string(same_decision) + "/" + std::to_string(queries));
  RecordProperty("resonated", std::to_string(resonances) + "/" + std::to_string(queries));
  EXPECT_GE(same_decision, 0.99 * queries);
  // The pruning is exact (a coarse match bounds the fine one), so in practice all agree.
  EXPECT_EQ(same_category, queries);
  EXPECT_GT(resonances, queries / 5) << "the data must exercise resonance as well as its absence";
  EXPECT_LT(resonances, queries * 4 / 5);
}

TEST(HierarchicalArt, NoResonanceAtTheTopCostsOnlyTheTopLevel) {
  HierarchicalArt art(PatchShape{4, 32}, {.vigilance = 0.85});
  PatchSampler sampler(12);
  for (int k = 0; k < 200; ++k) art.learn(sampler.smooth());
  // A patch of another kind (flat mid-grey maps would be close to everything; a dark patch is not).
  const Eigen::VectorXf novel = Eigen::VectorXf::Constant(4 * 32 * 32, 0.02f);
  auto buffers = art.makeBuffers();
  EXPECT_FALSE(art.classify(novel, buffers).resonated());
  EXPECT_EQ(buffers.visited[4], art.categoryCount());
  for (int l = 0; l < 4; ++l) EXPECT_EQ(buffers.visited[l], 0) << "level " << l;
}

TEST(HierarchicalArt, KnownPatternDescendsOnlyThroughItsCluster) {
  HierarchicalArt art(PatchShape{4, 32}, {.vigilance = 0.85, .learning_rate = 1.0});
  PatchSampler sampler(13);
  std::vector<Eigen::VectorXf> prototypes;
  for (int p = 0; p < 40; ++p) prototypes.push_back(sampler.smooth());
  for (int c = 0; c < 5; ++c)
    for (const auto& p : prototypes) art.learn(sampler.noisyCopy(p, 0.05));
  auto buffers = art.makeBuffers();
  const Resonance r = art.classify(sampler.noisyCopy(prototypes[7], 0.05), buffers);
  ASSERT_TRUE(r.resonated());
  EXPECT_LT(buffers.visited[0], art.categoryCount() / 4)
      << "the fine level must see few categories";
}

TEST(HierarchicalArt, RejectsPatchesOfWrongSizeOrRange) {
  HierarchicalArt art(PatchShape{4, 32}, {});
  EXPECT_THROW(art.classify(Eigen::VectorXf::Constant(100, 0.5f)), SmartError);
  EXPECT_THROW(art.classify(Eigen::VectorXf::Constant(4096, 1.5f)), SmartError);
}

}  // namespace
}  // namespace smart
