// The weights a collection ranks with (catalog/term_weights.h), on a real index of TOSCA
// characters: under ranking auto the rigid weight is the one the collection's own term agreement
// chooses, measured once and kept until the model count moves by a tenth, or a reindex; every
// search and similar ranks with it and says so; many searches at once get the same weights; a
// collection of ranking fused ranks with its own rigid_weight and measures nothing.
#include <gtest/gtest.h>

#include <thread>

#include "core/matching/rigid_distance.h"
#include "core/matching/term_agreement.h"
#include "support/catalog_fixture.h"
#include "support/http_testing.h"

namespace reebdex {
namespace {

using testing::tosca_mesh;

// 24 characters of eight kinds, analysed once for the suite (three poses of each).
const std::vector<std::string>& names() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> out;
    for (const char* kind :
         {"cat", "dog", "horse", "michael", "victoria", "david", "centaur", "wolf"})
      for (int pose : {0, 1, 2}) out.push_back(kind + std::to_string(pose));
    return out;
  }();
  return kNames;
}

class TermWeightsTest : public testing::CatalogFixture {
 protected:
  static void SetUpTestSuite() {
    analyses_ = new std::map<std::string, std::pair<std::string, MeshAnalysis>>();
    for (const std::string& name : names()) {
      std::string bytes = tosca_mesh(name == "david1"   ? "david10"
                                     : name == "david2" ? "david11"
                                     : name == "horse1" ? "horse5"
                                     : name == "horse2" ? "horse6"
                                                        : name);
      auto a = analyse_mesh_bytes(bytes, MeshFormat::off);
      ASSERT_TRUE(a) << name << ": " << a.error().message;
      (*analyses_)[name] = {std::move(bytes), std::move(*a)};
    }
  }
  static void TearDownTestSuite() {
    delete analyses_;
    analyses_ = nullptr;
  }
  // The first `n` characters into `collection` (made with `settings` if absent).
  void fill(const std::string& collection, std::size_t n, const SettingTexts& settings = {}) {
    if (catalog_->check_collection(collection)) {
      ASSERT_TRUE(catalog_->create_collection(collection, settings));
    }
    for (std::size_t i = 0; i < n; ++i) {
      const auto& [bytes, analysis] = analyses_->at(names()[i]);
      ModelToStore model{names()[i], names()[i].substr(0, 3), bytes, MeshFormat::off, &analysis};
      ASSERT_TRUE(index_->put_model(collection, model, true));
    }
  }
  // The weight the agreement of the collection as published chooses, measured here directly.
  TermAgreement agreement_now(const std::string& collection) {
    const auto c = index_->snapshot()->find(collection);
    std::vector<const ChartSet*> sample;
    for (std::size_t at : agreement_sample(c->models.size()))
      sample.push_back(&c->models.charts(at));
    return term_agreement(sample, c->settings.distance, 1);
  }
  static const std::string& bytes_of(const std::string& name) { return analyses_->at(name).first; }

  static inline std::map<std::string, std::pair<std::string, MeshAnalysis>>* analyses_ = nullptr;
};

TEST(AgreementStillStands, UntilTheModelCountMovesByATenth) {
  EXPECT_TRUE(agreement_still_stands(0, 0));
  EXPECT_FALSE(agreement_still_stands(0, 1));
  EXPECT_TRUE(agreement_still_stands(20, 21));
  EXPECT_FALSE(agreement_still_stands(20, 22));
  EXPECT_FALSE(agreement_still_stands(20, 18));
  EXPECT_TRUE(agreement_still_stands(1000, 1099));
  EXPECT_FALSE(agreement_still_stands(1000, 1100));
}

TEST_F(TermWeightsTest, AutoRanksWithTheWeightItsOwnAgreementChooses) {
  fill("c", 22);
  ASSERT_EQ(setting_text(index_->snapshot()->find("c")->settings, "ranking"), "auto");
  const TermAgreement expected = agreement_now("c");
  ASSERT_EQ(expected.models, 22u);
  auto answer = catalog_->search("c", bytes_of("cat0"), MeshFormat::off, 22);
  ASSERT_TRUE(answer) << answer.error().message;
  ASSERT_TRUE(answer->weights);
  const TermWeights& w = *answer->weights;
  ASSERT_TRUE(w.agreement);
  EXPECT_EQ(w.agreement->intrinsic, expected.intrinsic);
  EXPECT_EQ(w.agreement->extrinsic, expected.extrinsic);
  EXPECT_EQ(w.agreement->models, 22u);
  EXPECT_EQ(w.measured_at_models, 22u);
  EXPECT_EQ(w.rigid_weight, automatic_rigid_weight(expected));
  EXPECT_EQ(w.spectral_weight, 0.95);
  ASSERT_EQ(answer->ranked.size(), 22u);
  EXPECT_EQ(answer->collection->models.id(answer->ranked[0].index), "cat0");
  ModelDistanceOptions options;
  options.rigid_weight = w.rigid_weight;
  for (const RankedModel& r : answer->ranked) {
    EXPECT_LT(r.rigid, kNoRigidDistance);
    EXPECT_EQ(r.distance, method_distance(options, r.rcu, r.spectral, r.rigid));
  }
  // A similar and the collection's view rank with (and show) the same kept weights.
  auto similar = catalog_->similar("c", "dog0", 5);
  ASSERT_TRUE(similar) << similar.error().message;
  EXPECT_EQ(similar->weights->rigid_weight, w.rigid_weight);
  auto view = catalog_->collection("c");
  ASSERT_TRUE(view);
  EXPECT_EQ(view->weights.rigid_weight, w.rigid_weight);
  EXPECT_EQ(view->weights.measured_at_models, 22u);
}

TEST_F(TermWeightsTest, TheWeightIsKeptUntilTheCountMovesByATenth) {
  fill("c", 20);
  auto first = catalog_->search("c", bytes_of("cat0"), MeshFormat::off, 3);
  ASSERT_TRUE(first) << first.error().message;
  EXPECT_EQ(first->weights->measured_at_models, 20u);
  fill("c", 21);  // 5 %: kept
  auto kept = catalog_->search("c", bytes_of("cat0"), MeshFormat::off, 3);
  ASSERT_TRUE(kept);
  EXPECT_EQ(kept->weights->measured_at_models, 20u);
  EXPECT_EQ(kept->weights->rigid_weight, first->weights->rigid_weight);
  fill("c", 22);  // 10 %: measured again, on the collection as it is
  const TermAgreement now = agreement_now("c");
  auto again = catalog_->search("c", bytes_of("cat0"), MeshFormat::off, 3);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->weights->measured_at_models, 22u);
  EXPECT_EQ(again->weights->rigid_weight, automatic_rigid_weight(now));
  // A reindex (new charts, new generation) measures again even at the same count.
  ASSERT_TRUE(catalog_->reindex("c", {{"spectral_weight", "0.9"}}));
  auto reindexed = catalog_->search("c", bytes_of("cat0"), MeshFormat::off, 3);
  ASSERT_TRUE(reindexed);
  EXPECT_EQ(reindexed->weights->spectral_weight, 0.9);
  EXPECT_EQ(reindexed->weights->rigid_weight, automatic_rigid_weight(agreement_now("c")));
}

// What is kept goes with forget (a deleted collection's): the next call measures afresh.
TEST_F(TermWeightsTest, AForgottenCollectionIsMeasuredAfresh) {
  fill("c", 20);
  const auto at_20 = index_->snapshot()->find("c");
  fill("c", 21);
  const auto at_21 = index_->snapshot()->find("c");
  ASSERT_EQ(at_20->uid, at_21->uid);
  TermWeightCache cache;
  EXPECT_EQ(cache.weights(*at_20, 1).measured_at_models, 20u);
  EXPECT_EQ(cache.weights(*at_21, 1).measured_at_models, 20u);  // kept: 5 %
  cache.forget(at_21->uid);
  EXPECT_EQ(cache.weights(*at_21, 1).measured_at_models, 21u);
}

TEST_F(TermWeightsTest, SearchesAtOnceGetTheSameWeights) {
  fill("c", 24);
  std::vector<std::optional<TermWeights>> got(6);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < got.size(); ++t)
    threads.emplace_back([&, t] {
      auto answer = catalog_->similar("c", names()[t], 3);
      if (answer) got[t] = answer->weights;
    });
  for (std::thread& t : threads) t.join();
  const double expected = automatic_rigid_weight(agreement_now("c"));
  for (const auto& w : got) {
    ASSERT_TRUE(w);
    EXPECT_EQ(w->rigid_weight, expected);
    EXPECT_EQ(w->measured_at_models, 24u);
  }
}

// Partial search ranks by the charts alone: it has no weights, and measures nothing.
TEST_F(TermWeightsTest, APartialSearchHasNoWeights) {
  fill("c", 22);
  SearchScope scope(3);
  scope.mode = MatchMode::partial;
  auto similar = catalog_->similar("c", "cat0", scope);
  ASSERT_TRUE(similar) << similar.error().message;
  EXPECT_FALSE(similar->weights);
  auto global = catalog_->similar("c", "cat0", 3);
  ASSERT_TRUE(global) << global.error().message;
  ASSERT_TRUE(global->weights);
  EXPECT_EQ(global->weights->measured_at_models, 22u);
}

TEST_F(TermWeightsTest, FusedRanksWithItsOwnRigidWeight) {
  fill("c", 6, {{"ranking", "fused"}, {"rigid_weight", "0.3"}});
  auto answer = catalog_->search("c", bytes_of("cat0"), MeshFormat::off, 6);
  ASSERT_TRUE(answer) << answer.error().message;
  EXPECT_EQ(answer->weights->rigid_weight, 0.3);
  EXPECT_FALSE(answer->weights->agreement);
  EXPECT_EQ(answer->weights->measured_at_models, 0u);
  ModelDistanceOptions options;
  options.rigid_weight = 0.3;
  for (const RankedModel& r : answer->ranked)
    EXPECT_EQ(r.distance, method_distance(options, r.rcu, r.spectral, r.rigid));
}

}  // namespace
}  // namespace reebdex
