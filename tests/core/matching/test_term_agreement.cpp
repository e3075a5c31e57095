// The term agreement (core/matching/term_agreement.h): on collections built so that only one
// kind of term sees the classes, that kind's terms agree on neighbours and the other's do not,
// and the automatic rigid weight goes to the kind that sees them.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "core/matching/term_agreement.h"
#include "core/signatures/d2_distribution.h"
#include "support/tagged_chart_set.h"

namespace reebdex {
namespace {

constexpr int kClasses = 8, kPerClass = 5;

// A deterministic stream of values in [0, 1000), unrelated to any class.
struct Noise {
  std::uint64_t state = 12345;
  float next() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return float((state >> 33) % 1000);
  }
};

// One chart whose samples all hold `charts`; every other term is one value (three for the
// panorama, one per cylinder). Close values are near neighbours under each term.
ChartSet model(float charts, float spectrum, float panorama, float d2) {
  ChartSet s = testing::constant_disk(charts);
  s.log_spectrum = {spectrum};
  s.rigid = {panorama, panorama, panorama};
  s.d2.assign(kD2Bins, 0.0f);  // a histogram's size, its first bin holding the value
  s.d2[0] = d2;
  return s;
}

// Classes 100 apart, members 1 apart: a term given `class_value` sees the classes.
std::vector<ChartSet> collection(bool intrinsic_sees_classes) {
  std::vector<ChartSet> out;
  Noise noise;
  for (int c = 0; c < kClasses; ++c)
    for (int m = 0; m < kPerClass; ++m) {
      const float class_value = float(100 * c + m);
      const float a = noise.next(), b = noise.next();
      out.push_back(intrinsic_sees_classes ? model(class_value, class_value + 0.5f, a, b)
                                           : model(a, b, class_value, class_value + 0.5f));
    }
  return out;
}

std::vector<const ChartSet*> pointers(const std::vector<ChartSet>& sets) {
  std::vector<const ChartSet*> out;
  for (const ChartSet& s : sets) out.push_back(&s);
  return out;
}

TEST(TermAgreement, ThePosedCollectionsIntrinsicTermsAgree) {
  const auto sets = collection(true);
  const TermAgreement a = term_agreement(pointers(sets), {}, 2);
  EXPECT_EQ(a.models, sets.size());
  EXPECT_GT(a.intrinsic, 0.7);  // 4 of each model's 5 neighbours are its class, in both terms
  EXPECT_LT(a.extrinsic, 0.4);
  EXPECT_LT(automatic_rigid_weight(a), 0.01);
}

TEST(TermAgreement, TheAssetLibrarysRigidTermsAgree) {
  const auto sets = collection(false);
  const TermAgreement a = term_agreement(pointers(sets), {}, 2);
  EXPECT_GT(a.extrinsic, 0.7);
  EXPECT_LT(a.intrinsic, 0.4);
  EXPECT_GT(automatic_rigid_weight(a), 0.89);
  EXPECT_LE(automatic_rigid_weight(a), kMaxRigidWeight);
}

// Models without every term are left out; too few left and the weight is the even one.
TEST(TermAgreement, TooFewModelsWithEveryTermGiveTheEvenWeight) {
  auto sets = collection(false);
  for (std::size_t i = 0; i + kAgreementMinimum / 2 < sets.size(); ++i) sets[i].rigid.clear();
  const TermAgreement a = term_agreement(pointers(sets), {}, 1);
  EXPECT_LT(a.models, kAgreementMinimum);
  EXPECT_DOUBLE_EQ(automatic_rigid_weight(a), kMaxRigidWeight / 2);
}

// A chart distance that is NaN (ranking drops such models) ranks last among the neighbours, and
// the sort stays a strict order: the posed collection's agreement is what it was.
TEST(TermAgreement, ANaNDistanceRanksLast) {
  auto sets = collection(true);
  const TermAgreement clean = term_agreement(pointers(sets), {}, 1);
  sets[7].log_spectrum = {std::numeric_limits<float>::quiet_NaN()};
  const TermAgreement with_nan = term_agreement(pointers(sets), {}, 1);
  EXPECT_NEAR(with_nan.intrinsic, clean.intrinsic, 0.05);
  EXPECT_LT(automatic_rigid_weight(with_nan), 0.01);
}

TEST(TermAgreement, TheSampleSpreadsOverTheCollection) {
  EXPECT_EQ(agreement_sample(3), (std::vector<std::size_t>{0, 1, 2}));
  const auto big = agreement_sample(10'000);
  ASSERT_EQ(big.size(), kAgreementSample);
  EXPECT_EQ(big.front(), 0u);
  EXPECT_GT(big.back(), 9'900u);
  EXPECT_TRUE(std::is_sorted(big.begin(), big.end()));
}

}  // namespace
}  // namespace reebdex
