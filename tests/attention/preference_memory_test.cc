// Preference and refusal: trained patterns are reinforced or inhibited, others left alone.
#include "attention/preference_memory.h"

#include <gtest/gtest.h>

#include "attention/synthetic_patches.h"
#include "core/error.h"

namespace smart {
namespace {

using testing::PatchSampler;

TEST(PreferenceMemory, RefusedPatternsSinkPreferredRiseOthersStay) {
  PreferenceMemory memory;
  PatchSampler sampler(21);
  const Eigen::VectorXf liked = sampler.smooth(), disliked = sampler.smooth(),
                        other = sampler.smooth();
  for (int k = 0; k < 5; ++k) {
    memory.train(sampler.noisyCopy(liked, 0.04), Supervision::Prefer);
    memory.train(sampler.noisyCopy(disliked, 0.04), Supervision::Refuse);
    memory.train(sampler.noisyCopy(other, 0.04), Supervision::Ignore);
  }
  EXPECT_GE(memory.preferred().categoryCount(), 1);
  EXPECT_GE(memory.refused().categoryCount(), 1);
  auto buffers = memory.makeBuffers();
  for (int k = 0; k < 10; ++k) {
    const PreferenceVerdict v_liked = memory.judge(sampler.noisyCopy(liked, 0.04), buffers);
    EXPECT_TRUE(v_liked.preferred.resonated());
    EXPECT_FALSE(v_liked.refused.resonated());
    EXPECT_GT(memory.gain(v_liked), 3.0);
    const PreferenceVerdict v_disliked = memory.judge(sampler.noisyCopy(disliked, 0.04), buffers);
    EXPECT_TRUE(v_disliked.refused.resonated());
    EXPECT_LT(memory.gain(v_disliked), 0.25);
    const PreferenceVerdict v_other = memory.judge(sampler.noisyCopy(other, 0.04), buffers);
    EXPECT_FALSE(v_other.preferred.resonated());
    EXPECT_FALSE(v_other.refused.resonated());
    EXPECT_DOUBLE_EQ(memory.gain(v_other), 1.0);
  }
}

TEST(PreferenceMemory, PreferenceNeedsThePreferredMemoryClearlyCloser) {
  // Margin 0.2: preferred when its mismatch 1 - s_p is below 0.8 times the refused one's; the
  // reinforcement then follows the contrast 1 - (1 - s_p) / (1 - s_r).
  PreferenceMemory memory({}, {.vigilance = 0.8},
                          {.reinforcement = 2.0, .inhibition = 0.5, .preference_margin = 0.2});
  PreferenceVerdict v;
  EXPECT_DOUBLE_EQ(memory.gain(v), 1.0) << "no resonance leaves the region";
  v.preferred = {.category = 0, .choice = 0.5, .match = 0.9};
  EXPECT_DOUBLE_EQ(memory.gain(v), 1.0 + 2.0 * 0.9) << "only the preferred memory resonates";
  v.refused = {.category = 3, .choice = 0.5, .match = 0.8};
  EXPECT_NEAR(memory.gain(v), 1.0 + 2.0 * (1.0 - 0.1 / 0.2), 1e-12) << "clearly closer";
  v.refused.match = 0.87;
  EXPECT_NEAR(memory.gain(v), 1.0 + 2.0 * (1.0 - 0.1 / 0.13), 1e-12) << "just past the margin";
  v.refused.match = 0.88;
  EXPECT_DOUBLE_EQ(memory.gain(v), 1.0 - 0.5 * 0.88)
      << "preferred is closer, but by less than the margin: the refused resonance decides";
  v.refused.match = 0.95;
  EXPECT_DOUBLE_EQ(memory.gain(v), 1.0 - 0.5 * 0.95) << "refused is the closer";
  v.preferred = {};
  EXPECT_DOUBLE_EQ(memory.gain(v), 1.0 - 0.5 * 0.95) << "only the refused memory resonates";
  v.preferred = {.category = 1, .choice = 0.5, .match = 1.0};
  v.refused.match = 1.0;
  EXPECT_DOUBLE_EQ(memory.gain(v), 0.5) << "two perfect matches: refused, no division by zero";
}

// Regions between a preferred and a refused pattern: the more of the preferred pattern a region
// holds, the more it is raised; one about as near the refused pattern is refused, not raised.
TEST(PreferenceMemory, ABlendIsRaisedLessThanThePreferredPatternAndAnEvenBlendIsRefused) {
  PreferenceMemory memory({}, kPreferenceArtDefaults, {.recognition_vigilance = 0.7});
  PatchSampler sampler(5);
  const Eigen::VectorXf liked = sampler.smooth(), disliked = sampler.smooth();
  for (int k = 0; k < 5; ++k) {
    memory.train(sampler.noisyCopy(liked, 0.02), Supervision::Prefer);
    memory.train(sampler.noisyCopy(disliked, 0.02), Supervision::Refuse);
  }
  auto buffers = memory.makeBuffers();
  auto gainOf = [&](double share_liked) {
    const Eigen::VectorXf blend = share_liked * liked + (1.0 - share_liked) * disliked;
    const PreferenceVerdict v = memory.judge(blend, buffers);
    EXPECT_TRUE(v.preferred.resonated() && v.refused.resonated()) << "share " << share_liked;
    return memory.gain(v);
  };
  const double pure = gainOf(1.0), most = gainOf(0.8), some = gainOf(0.65), even = gainOf(0.5);
  EXPECT_GT(pure, most);
  EXPECT_GT(most, some);
  EXPECT_GT(some, 1.0) << "still clearly nearer the preferred pattern";
  EXPECT_LT(some, 0.75 * pure) << "raised in proportion to the contrast, not all alike";
  EXPECT_LT(gainOf(0.54), 1.0) << "nearer the preferred pattern by less than the margin: refused";
  EXPECT_LT(even, 1.0) << "as near one as the other: refused";
  EXPECT_LT(gainOf(0.2), 1.0);
}

TEST(PreferenceMemory, MarginZeroIsTheCloserMemoryAndBadMarginsAreRefused) {
  PreferenceMemory memory({}, {.vigilance = 0.8},
                          {.reinforcement = 2.0, .inhibition = 0.5, .preference_margin = 0.0});
  PreferenceVerdict v;
  v.preferred = {.category = 0, .choice = 0.5, .match = 0.91};
  v.refused = {.category = 1, .choice = 0.5, .match = 0.90};
  EXPECT_GT(memory.gain(v), 1.0) << "closer by any amount";
  v.preferred.match = 0.90;
  EXPECT_DOUBLE_EQ(memory.gain(v), 1.0 - 0.5 * 0.90) << "a tie refuses";
  EXPECT_THROW(PreferenceMemory({}, {}, {.inhibition = 1.5}), SmartError);
  EXPECT_THROW(PreferenceMemory({}, {}, {.preference_margin = 1.0}), SmartError);
  EXPECT_THROW(PreferenceMemory({}, {}, {.preference_margin = -0.1}), SmartError);
}

}  // namespace
}  // namespace smart
