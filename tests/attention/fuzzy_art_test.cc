// Textbook properties of fuzzy ART (Eqs. 2-4) and a small example computed by hand.
#include "attention/fuzzy_art.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "core/error.h"

namespace smart {
namespace {

Eigen::VectorXf coded(std::initializer_list<float> a) {
  Eigen::VectorXf v(a.size());
  int i = 0;
  for (float x : a) v[i++] = x;
  Eigen::VectorXf x(2 * v.size());
  complementCode(v, x);
  return x;
}

Eigen::VectorXf randomCoded(std::mt19937_64& rng, int m) {
  std::uniform_real_distribution<float> unit(0, 1);
  Eigen::VectorXf a(m);
  for (float& v : a) v = unit(rng);
  Eigen::VectorXf x(2 * m);
  complementCode(a, x);
  return x;
}

TEST(ComplementCoding, NormIsInputSizeForAnyInput) {
  std::mt19937_64 rng(1);
  for (int m : {1, 7, 4096}) {
    for (int k = 0; k < 20; ++k) {
      const Eigen::VectorXf x = randomCoded(rng, m);
      EXPECT_NEAR(x.sum(), m, 1e-6 * m);
      EXPECT_GE(x.minCoeff(), 0.0f);
      EXPECT_LE(x.maxCoeff(), 1.0f);
    }
  }
  EXPECT_FLOAT_EQ(coded({0, 0, 0}).sum(), 3.0f);
  EXPECT_FLOAT_EQ(coded({1, 1, 1}).sum(), 3.0f);
}

TEST(FuzzyArt, FastLearningLearnsInOnePresentationThenResonates) {
  std::mt19937_64 rng(2);
  FuzzyArt art(64, {.choice_alpha = 0.001, .vigilance = 0.9, .learning_rate = 1.0});
  std::vector<Eigen::VectorXf> inputs;
  for (int k = 0; k < 10; ++k) inputs.push_back(randomCoded(rng, 64));
  for (const auto& x : inputs) {
    EXPECT_FALSE(art.classify(x).resonated()) << "uniform noise patterns are far apart";
    const Resonance r = art.learn(x);
    EXPECT_TRUE(r.recruited);
    const Resonance again = art.classify(x);
    ASSERT_TRUE(again.resonated());
    EXPECT_EQ(again.category, r.category);
    EXPECT_NEAR(again.match, 1.0, 1e-6);
  }
  EXPECT_EQ(art.categoryCount(), 10);
}

TEST(FuzzyArt, VigilanceOneMakesOneCategoryPerDistinctInput) {
  std::mt19937_64 rng(3);
  FuzzyArt art(16, {.choice_alpha = 0.01, .vigilance = 1.0, .learning_rate = 1.0});
  std::vector<Eigen::VectorXf> inputs;
  for (int k = 0; k < 25; ++k) inputs.push_back(randomCoded(rng, 16));
  // Two near-copies: distinct inputs, however close, get categories of their own.
  inputs.push_back(inputs[0]);
  inputs.back()[3] = std::min(1.0f, inputs.back()[3] + 0.01f);
  inputs.back()[16 + 3] = 1.0f - inputs.back()[3];
  std::vector<int> category(inputs.size());
  for (int epoch = 0; epoch < 2; ++epoch)
    for (size_t i = 0; i < inputs.size(); ++i) {
      const Resonance r = art.learn(inputs[i]);
      if (epoch == 0)
        category[i] = r.category;
      else
        EXPECT_EQ(r.category, category[i]) << "input " << i << " moved category";
    }
  EXPECT_EQ(art.categoryCount(), static_cast<int>(inputs.size()));
}

TEST(FuzzyArt, WeightsNeverIncrease) {
  std::mt19937_64 rng(4);
  FuzzyArt art(32, {.choice_alpha = 0.01, .vigilance = 0.6, .learning_rate = 0.4});
  int adaptations = 0;
  for (int k = 0; k < 300; ++k) {
    const Eigen::MatrixXf before = art.weights();
    const Resonance r = art.learn(randomCoded(rng, 32));
    if (!r.recruited) ++adaptations;
    const Eigen::MatrixXf after = art.weights().leftCols(before.cols());
    EXPECT_TRUE((after.array() <= before.array()).all()) << "step " << k;
  }
  EXPECT_GT(adaptations, 50) << "the test must exercise Eq. 4, not only recruitment";
}

TEST(FuzzyArt, TrainingOnNewDataKeepsOldPatternsResonating) {
  std::mt19937_64 rng(5);
  std::normal_distribution<float> noise(0, 0.05f);
  FuzzyArt art(64, {.choice_alpha = 0.001, .vigilance = 0.85, .learning_rate = 1.0});
  // Set A and set B: noisy copies of different prototypes, learned one after the other.
  auto cluster = [&](int prototypes, int copies) {
    std::vector<Eigen::VectorXf> set;
    for (int p = 0; p < prototypes; ++p) {
      const Eigen::VectorXf proto = randomCoded(rng, 64);
      for (int c = 0; c < copies; ++c) {
        Eigen::VectorXf a = proto.head(64);
        for (float& v : a) v = std::clamp(v + noise(rng), 0.0f, 1.0f);
        Eigen::VectorXf x(128);
        complementCode(a, x);
        set.push_back(x);
      }
    }
    return set;
  };
  const auto set_a = cluster(5, 8), set_b = cluster(20, 8);
  for (const auto& x : set_a) art.learn(x);
  const int categories_a = art.categoryCount();
  for (const auto& x : set_a) ASSERT_TRUE(art.classify(x).resonated());
  for (const auto& x : set_b) art.learn(x);
  EXPECT_GT(art.categoryCount(), categories_a) << "set B must need categories of its own";
  for (const auto& x : set_a) EXPECT_TRUE(art.classify(x).resonated()) << "catastrophic forgetting";
}

// By hand, M = 2, alpha = 0.5, rho = 0.7, eta = 0.5; X = (a1, a2, 1-a1, 1-a2), |.| = sum.
// 1. a = (.5,.3): X = (.5,.3,.5,.7); no category: commit W0 = X, |W0| = 2.
// 2. a = (.5,.8): X = (.5,.8,.5,.2); X^W0 = (.5,.3,.5,.2) = 1.5; T0 = 1.5/2.5 = .6;
//    match 1.5/2 = .75 >= .7: resonance. W0 = .5(.5,.3,.5,.2) + .5(.5,.3,.5,.7) = (.5,.3,.5,.45).
// 3. a = (.8,.7): X = (.8,.7,.2,.3); X^W0 = (.5,.3,.2,.3) = 1.3; T0 = 1.3/2.25 = .5778;
//    match .65 < .7: reset; commit W1 = X = (.8,.7,.2,.3), |W1| = 2.
// 4. a = (.2,.3): X = (.2,.3,.8,.7); X^W0 = (.2,.3,.5,.45) = 1.45, T0 = 1.45/2.25 = .6444,
//    X^W1 = (.2,.3,.2,.3) = 1, T1 = 1/2.5 = .4; W0 first, match .725: resonance.
//    W0 = .5(.2,.3,.5,.45) + .5(.5,.3,.5,.45) = (.35,.3,.5,.45), |W0| = 1.6.
// 5. a = (.4,.8): X = (.4,.8,.6,.2); X^W0 = (.35,.3,.5,.2) = 1.35, T0 = 1.35/2.1 = .6429;
//    X^W1 = (.4,.7,.2,.2) = 1.5, T1 = 1.5/2.5 = .6. W0 first: match .675 < .7, reset;
//    W1: match .75, resonance. W1 = .5(.4,.7,.2,.2) + .5(.8,.7,.2,.3) = (.6,.7,.2,.25).
TEST(FuzzyArt, SmallExampleMatchesTheHandComputation) {
  FuzzyArt art(2, {.choice_alpha = 0.5, .vigilance = 0.7, .learning_rate = 0.5});
  const double tol = 1e-6;

  EXPECT_TRUE(art.search(coded({.5f, .3f})).empty());
  EXPECT_TRUE(art.learn(coded({.5f, .3f})).recruited);

  auto steps = art.search(coded({.5f, .8f}));
  ASSERT_EQ(steps.size(), 1u);
  EXPECT_NEAR(steps[0].choice, 0.6, tol);
  EXPECT_NEAR(steps[0].match, 0.75, tol);
  EXPECT_FALSE(steps[0].reset);
  Resonance r = art.learn(coded({.5f, .8f}));
  EXPECT_EQ(r.category, 0);
  EXPECT_FALSE(r.recruited);
  EXPECT_TRUE(art.weight(0).isApprox(Eigen::Vector4f(.5f, .3f, .5f, .45f), 1e-6f));

  steps = art.search(coded({.8f, .7f}));
  ASSERT_EQ(steps.size(), 1u);
  EXPECT_NEAR(steps[0].choice, 1.3 / 2.25, tol);
  EXPECT_NEAR(steps[0].match, 0.65, tol);
  EXPECT_TRUE(steps[0].reset);
  r = art.learn(coded({.8f, .7f}));
  EXPECT_TRUE(r.recruited);
  EXPECT_EQ(r.category, 1);
  EXPECT_TRUE(art.weight(1).isApprox(Eigen::Vector4f(.8f, .7f, .2f, .3f), 1e-6f));

  steps = art.search(coded({.2f, .3f}));
  ASSERT_EQ(steps.size(), 1u);  // W0 resonates first; W1 (T = .4) is never reached
  EXPECT_EQ(steps[0].category, 0);
  EXPECT_NEAR(steps[0].choice, 1.45 / 2.25, tol);
  EXPECT_NEAR(steps[0].match, 0.725, tol);
  EXPECT_EQ(art.learn(coded({.2f, .3f})).category, 0);
  EXPECT_TRUE(art.weight(0).isApprox(Eigen::Vector4f(.35f, .3f, .5f, .45f), 1e-6f));

  steps = art.search(coded({.4f, .8f}));
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[0].category, 0);
  EXPECT_NEAR(steps[0].choice, 1.35 / 2.1, tol);
  EXPECT_NEAR(steps[0].match, 0.675, tol);
  EXPECT_TRUE(steps[0].reset);
  EXPECT_EQ(steps[1].category, 1);
  EXPECT_NEAR(steps[1].choice, 0.6, tol);
  EXPECT_NEAR(steps[1].match, 0.75, tol);
  EXPECT_FALSE(steps[1].reset);
  r = art.learn(coded({.4f, .8f}));
  EXPECT_EQ(r.category, 1);
  EXPECT_NEAR(r.choice, 0.6, tol);
  EXPECT_TRUE(art.weight(1).isApprox(Eigen::Vector4f(.6f, .7f, .2f, .25f), 1e-6f));
  EXPECT_TRUE(art.weight(0).isApprox(Eigen::Vector4f(.35f, .3f, .5f, .45f), 1e-6f));
  EXPECT_EQ(art.categoryCount(), 2);
}

TEST(FuzzyArt, ClassifyAgreesWithTheSearchInOrderOfChoice) {
  std::mt19937_64 rng(6);
  FuzzyArt art(8, {.choice_alpha = 0.01, .vigilance = 0.7, .learning_rate = 0.5});
  for (int k = 0; k < 200; ++k) art.learn(randomCoded(rng, 8));
  int resonances = 0;
  for (int k = 0; k < 500; ++k) {
    const Eigen::VectorXf x = randomCoded(rng, 8);
    const auto steps = art.search(x);
    const Resonance r = art.classify(x);
    const bool searched_to_resonance = !steps.empty() && !steps.back().reset;
    ASSERT_EQ(r.resonated(), searched_to_resonance);
    if (r.resonated()) {
      ++resonances;
      EXPECT_EQ(r.category, steps.back().category);
    }
  }
  EXPECT_GT(resonances, 50);
}

TEST(FuzzyArt, RejectsBadParametersAndInputs) {
  EXPECT_THROW(FuzzyArt(0, {}), SmartError);
  EXPECT_THROW(FuzzyArt(4, {.vigilance = 1.5}), SmartError);
  EXPECT_THROW(FuzzyArt(4, {.learning_rate = 0}), SmartError);
  EXPECT_THROW(FuzzyArt(4, {.choice_alpha = 0}), SmartError);
  FuzzyArt art(4, {});
  EXPECT_THROW(art.classify(Eigen::VectorXf::Constant(4, 0.5f)), SmartError);
  EXPECT_THROW(art.commit(Eigen::VectorXf::Constant(8, 1.5f)), SmartError);
  EXPECT_THROW(art.adapt(0, Eigen::VectorXf::Constant(8, 0.5f)), SmartError);
}

}  // namespace
}  // namespace smart
