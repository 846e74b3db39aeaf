// Fuzzy ART query speed: one patch (4 maps of 32x32) against memories of 100, 1,000 and 10,000
// categories, flat network vs the five-level hierarchy (issue 4: hierarchy >= 5x faster at
// 10,000, a query at 1,000 under 50 us).
#include <benchmark/benchmark.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "../attention/synthetic_patches.h"
#include "attention/hierarchical_art.h"

namespace smart {
namespace {

using testing::PatchSampler;

enum class Data {
  ClusteredKnown,  // categories: noisy copies of smooth prototypes, 10 per prototype; query: a new
                   // copy of a stored prototype (resonates)
  ClusteredNovel,  // same memory; query: a new smooth patch (resonates nowhere)
  UniformNoise,    // categories and query: i.i.d. uniform noise (worst case for pruning)
};

constexpr int kCopiesPerPrototype = 10;
constexpr double kCopyNoise = 0.05;
constexpr int kQueries = 16;

struct Fixture {
  Data data;
  int categories;
  std::unique_ptr<HierarchicalArt> art;
  std::vector<Eigen::VectorXf> queries;
};

// One memory at a time (10,000 categories take 440 MB): benchmarks of the same memory run
// one after the other, so each is built once.
const Fixture& fixture(Data data, int categories) {
  static std::unique_ptr<Fixture> cached;
  const Data memory_kind = data == Data::ClusteredNovel ? Data::ClusteredKnown : data;
  if (cached && cached->data == memory_kind && cached->categories == categories) {
    cached->queries.clear();
  } else {
    cached.reset();
    cached = std::make_unique<Fixture>();
    cached->data = memory_kind;
    cached->categories = categories;
    cached->art = std::make_unique<HierarchicalArt>(
        PatchShape{4, 32},
        FuzzyArtParams{.choice_alpha = 0.001, .vigilance = 0.85, .learning_rate = 1.0});
    cached->art->reserve(categories);
  }
  PatchSampler sampler(7);
  std::vector<Eigen::VectorXf> prototypes;
  for (int p = 0; p < std::max(1, categories / kCopiesPerPrototype); ++p)
    prototypes.push_back(sampler.smooth());
  Eigen::VectorXf coded(2 * 4 * 32 * 32);
  while (cached->art->categoryCount() < categories) {
    const int j = cached->art->categoryCount();
    const Eigen::VectorXf patch =
        memory_kind == Data::UniformNoise
            ? sampler.uniform()
            : sampler.noisyCopy(prototypes[j % prototypes.size()], kCopyNoise);
    complementCode(patch, coded);
    cached->art->commitWeights(coded);  // a stored category per patch: the memory size is exact
  }
  PatchSampler query_sampler(8);  // its own stream: flat and hierarchy get the same queries
  for (int q = 0; q < kQueries; ++q) {
    switch (data) {
      case Data::ClusteredKnown:
        cached->queries.push_back(
            query_sampler.noisyCopy(prototypes[(q * 7) % prototypes.size()], kCopyNoise));
        break;
      case Data::ClusteredNovel:
        cached->queries.push_back(query_sampler.smooth());
        break;
      case Data::UniformNoise:
        cached->queries.push_back(query_sampler.uniform());
        break;
    }
  }
  return *cached;
}

void BM_ArtQueryFlat(benchmark::State& state, Data data) {
  const Fixture& f = fixture(data, static_cast<int>(state.range(0)));
  Eigen::VectorXf coded(2 * 4 * 32 * 32);
  int q = 0, resonated = 0;
  for (auto _ : state) {
    complementCode(f.queries[q], coded);
    const Resonance r = f.art->finest().classify(coded);
    resonated += r.resonated();
    benchmark::DoNotOptimize(r);
    q = (q + 1) % kQueries;
  }
  state.counters["resonated"] = double(resonated) / double(state.iterations());
}

void BM_ArtQueryHierarchical(benchmark::State& state, Data data) {
  const Fixture& f = fixture(data, static_cast<int>(state.range(0)));
  auto buffers = f.art->makeBuffers();
  int q = 0, resonated = 0;
  std::array<double, HierarchicalArt::kMaxLevels> visited{};
  for (auto _ : state) {
    const Resonance r = f.art->classify(f.queries[q], buffers);
    resonated += r.resonated();
    for (int l = 0; l < f.art->levels(); ++l) visited[l] += buffers.visited[l];
    benchmark::DoNotOptimize(r);
    q = (q + 1) % kQueries;
  }
  state.counters["resonated"] = double(resonated) / double(state.iterations());
  // Categories compared per query at each level (side 32 = the finest): what pruning left.
  for (int l = 0; l < f.art->levels(); ++l)
    state.counters["at_" + std::to_string(f.art->sideAt(l))] =
        visited[l] / double(state.iterations());
}

#define SMART_ART_BENCH(data_name, data)                      \
  BENCHMARK_CAPTURE(BM_ArtQueryFlat, data_name, data)         \
      ->Arg(100)                                              \
      ->Arg(1000)                                             \
      ->Arg(10000)                                            \
      ->Unit(benchmark::kMicrosecond);                        \
  BENCHMARK_CAPTURE(BM_ArtQueryHierarchical, data_name, data) \
      ->Arg(100)                                              \
      ->Arg(1000)                                             \
      ->Arg(10000)                                            \
      ->Unit(benchmark::kMicrosecond)

SMART_ART_BENCH(clustered_known, Data::ClusteredKnown);
SMART_ART_BENCH(clustered_novel, Data::ClusteredNovel);
SMART_ART_BENCH(uniform_noise, Data::UniformNoise);

}  // namespace
}  // namespace smart
