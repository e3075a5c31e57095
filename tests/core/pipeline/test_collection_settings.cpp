// The settings list: every setting reads back what was written, defaults are the options'
// defaults, and every refusal names the setting.
#include <gtest/gtest.h>

#include "core/pipeline/collection_settings.h"

namespace reebdex {
namespace {

TEST(CollectionSettings, DefaultsAreTheOptionsDefaults) {
  const CollectionSettings s;
  EXPECT_EQ(setting_text(s, "persistence"), "0.07");
  EXPECT_EQ(setting_text(s, "feature_radius"), "0.1");
  EXPECT_EQ(setting_text(s, "chart_metric"), "log");
  EXPECT_EQ(setting_text(s, "unmatched"), "constant");
  EXPECT_EQ(setting_text(s, "area_weight"), "true");
  EXPECT_EQ(setting_text(s, "max_vertices"), "2000000");
  EXPECT_EQ(setting_text(s, "simplify_above"), "100000");
  EXPECT_EQ(setting_text(s, "repair"), "auto");
  EXPECT_EQ(setting_text(s, "eigenvalues"), "20");
  EXPECT_EQ(setting_text(s, "spectrum_vertices"), "10000");
  EXPECT_EQ(setting_text(s, "spectral_distance"), "log");
  EXPECT_EQ(setting_text(s, "signature_version"), std::to_string(kSignatureVersion));
  EXPECT_EQ(setting_texts(s).size(), collection_setting_specs().size());
}

TEST(CollectionSettings, EveryTextReadsBackToTheSameSettings) {
  CollectionSettings changed;
  ASSERT_FALSE(set_settings(
      changed,
      {{"persistence", "0.1"},      {"feature_radius", "0.15"},   {"span_floor", "0.03"},
       {"max_vertices", "100000"},  {"max_faces", "400000"},      {"min_vertices", "0"},
       {"simplify_above", "50000"}, {"max_hole_area", "0.25"},    {"repair", "strict"},
       {"wrap_resolution", "96"},   {"eigenvalues", "10"},        {"spectrum_vertices", "3000"},
       {"chart_metric", "l1"},      {"unmatched", "neutral"},     {"unmatched_price", "2.5"},
       {"area_weight", "false"},    {"attribute_weight", "0.5"},  {"normalise", "true"},
       {"split_disks", "1"},        {"ranking", "spectral"},      {"spectral_weight", "0.5"},
       {"rigid_weight", "0.25"},    {"spectral_distance", "weyl"}}));
  EXPECT_DOUBLE_EQ(changed.analysis.signature.persistence_fraction, 0.1);
  EXPECT_EQ(changed.analysis.read.max_vertices, 100000u);
  EXPECT_EQ(changed.analysis.clean.max_vertices, 100000u);
  EXPECT_EQ(changed.analysis.simplify_above, 50000);
  EXPECT_EQ(changed.distance.metric, ChartMetric::signature_l1);
  EXPECT_EQ(changed.distance.unmatched, UnmatchedCost::neutral);
  EXPECT_FALSE(changed.distance.area_weighted);
  EXPECT_TRUE(changed.distance.split_disks_by_extremum);
  EXPECT_EQ(changed.analysis.repair, RepairMode::strict);
  EXPECT_EQ(changed.analysis.wrap.resolution, 96);
  EXPECT_EQ(changed.distance.method, RankingMethod::spectral);
  EXPECT_FALSE(changed.automatic_rigid_weight);
  EXPECT_DOUBLE_EQ(changed.distance.rigid_weight, 0.25);
  EXPECT_EQ(changed.distance.spectral_form, SpectralForm::weyl_l2);
  // Every setting differs from the defaults but the version.
  EXPECT_EQ(differing_settings(changed, CollectionSettings{}).size(),
            collection_setting_specs().size() - 1);

  CollectionSettings read_back;
  ASSERT_FALSE(set_settings(read_back, setting_texts(changed), true));
  EXPECT_EQ(setting_texts(read_back), setting_texts(changed));
  EXPECT_TRUE(differing_settings(read_back, changed).empty());
}

// New collections rank by `auto`: the fused distance with the rigid weight their own term
// agreement chooses; each method reads back as itself, and `auto` as `auto`, not `fused`.
TEST(CollectionSettings, RankingAutoIsTheDefaultAndEveryMethodReadsBack) {
  const CollectionSettings defaults;
  EXPECT_EQ(setting_text(defaults, "ranking"), "auto");
  EXPECT_TRUE(defaults.automatic_rigid_weight);
  EXPECT_EQ(defaults.distance.method, RankingMethod::fused);
  for (const char* method : {"rcu", "spectral", "rigid", "fused", "auto"}) {
    CollectionSettings s;
    ASSERT_FALSE(set_setting(s, "ranking", method)) << method;
    EXPECT_EQ(setting_text(s, "ranking"), method);
    EXPECT_EQ(s.automatic_rigid_weight, std::string(method) == "auto");
  }
  CollectionSettings rigid;
  ASSERT_FALSE(set_setting(rigid, "ranking", "rigid"));
  EXPECT_EQ(rigid.distance.method, RankingMethod::rigid);
  // The rigid term alone needs no spectrum; fused and auto do.
  EXPECT_FALSE(set_settings(rigid, {{"eigenvalues", "0"}}));
  CollectionSettings fused;
  EXPECT_TRUE(set_settings(fused, {{"ranking", "auto"}, {"eigenvalues", "0"}}));
  EXPECT_TRUE(set_setting(fused, "rigid_weight", "1.5"));
}

TEST(CollectionSettings, RealsKeepEveryBit) {
  CollectionSettings s;
  s.analysis.signature.persistence_fraction = 0.1 + 1e-17 * 3;  // not a short decimal
  s.distance.unmatched_price = 1.0 / 3.0;
  CollectionSettings back;
  ASSERT_FALSE(set_settings(back, setting_texts(s), true));
  EXPECT_EQ(back.analysis.signature.persistence_fraction,
            s.analysis.signature.persistence_fraction);
  EXPECT_EQ(back.distance.unmatched_price, s.distance.unmatched_price);
}

// Each refusal is invalid_setting and its message names the setting.
void expect_refused(std::string_view name, std::string_view text, std::string_view named) {
  CollectionSettings s;
  const auto before = setting_texts(s);
  const auto refused = set_setting(s, name, text);
  ASSERT_TRUE(refused) << name << "=" << text;
  EXPECT_EQ(refused->code, "invalid_setting");
  EXPECT_NE(refused->message.find(named), std::string::npos) << refused->message;
  EXPECT_EQ(setting_texts(s), before) << "a refused value changed the settings";
}

TEST(CollectionSettings, RefusalsNameTheSetting) {
  expect_refused("persistance", "0.1", "persistance");
  expect_refused("persistence", "abc", "persistence");
  expect_refused("persistence", "0.1x", "persistence");
  expect_refused("persistence", "", "persistence");
  expect_refused("persistence", "0", "persistence");  // would keep every branch
  expect_refused("persistence", "1.5", "persistence");
  expect_refused("persistence", "nan", "persistence");
  expect_refused("feature_radius", "-0.1", "feature_radius");
  expect_refused("max_vertices", "1.5", "max_vertices");
  expect_refused("max_vertices", "3", "max_vertices");
  expect_refused("max_vertices", "99999999999999999999", "max_vertices");
  expect_refused("chart_metric", "L1", "chart_metric");
  expect_refused("unmatched", "cheap", "unmatched");
  expect_refused("spectral_distance", "shapedna", "spectral_distance");
  expect_refused("area_weight", "yes", "area_weight");
  expect_refused("signature_version", "1", "signature_version");  // reebdex's own
}

// Ranking by the spectrum needs one: refused with no eigenvalues kept, whichever is given first,
// and accepted for the charts alone (as collections made before the spectrum are).
TEST(CollectionSettings, RankingByTheSpectrumWithoutEigenvaluesIsRefused) {
  for (const char* ranking : {"spectral", "fused"}) {
    CollectionSettings s;
    const auto refused = set_settings(s, {{"eigenvalues", "0"}, {"ranking", ranking}});
    ASSERT_TRUE(refused) << ranking;
    EXPECT_EQ(refused->code, "invalid_setting");
    EXPECT_NE(refused->message.find("eigenvalues"), std::string::npos) << refused->message;
    CollectionSettings t;
    EXPECT_TRUE(set_settings(t, {{"ranking", ranking}, {"eigenvalues", "0"}})) << ranking;
  }
  CollectionSettings charts_only;
  EXPECT_FALSE(set_settings(charts_only, {{"ranking", "rcu"}, {"eigenvalues", "0"}}));
  EXPECT_EQ(charts_only.analysis.spectrum.eigenvalues, 0);
}

TEST(CollectionSettings, TheVersionIsSetOnlyInternally) {
  CollectionSettings s;
  EXPECT_FALSE(set_setting(s, "signature_version", "1", true));
  EXPECT_EQ(s.signature_version, 1);
  EXPECT_FALSE(find_setting("signature_version")->user_settable);
  // Given with reebdex's own value (settings copied from another collection), it is a no-op.
  CollectionSettings copy;
  EXPECT_FALSE(set_settings(copy, setting_texts(CollectionSettings{})));
  EXPECT_TRUE(find_setting("persistence")->user_settable);
  EXPECT_EQ(find_setting("nope"), nullptr);
}

}  // namespace
}  // namespace reebdex
