// A search's label and payload filters, evaluated on the pages' filter columns
// (storage/page_filter_columns.h), admit exactly the models the model-by-model evaluation through
// each parsed payload admitted before the columns: over random payloads (missing members, numbers
// and strings that write alike, nested values, unicode and NUL bytes), random filters and labels,
// and pages edited at random (inserts, replacements, payload changes, deletes, splits).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <random>

#include "catalog/search_scope.h"
#include "support/tagged_chart_set.h"

namespace reebdex {
namespace {

using nlohmann::json;
using testing::tagged;

// The evaluation the columns replaced, model by model (catalog/search_scope.cpp before them).
std::vector<std::uint8_t> admitted_by_payloads(const ModelPages& models, const SearchScope& scope) {
  if (!scope.filtered()) return {};
  std::vector<std::uint8_t> admitted(models.size(), 0);
  for (std::size_t i = 0; i < models.size(); ++i) {
    if (!scope.labels.empty() &&
        std::find(scope.labels.begin(), scope.labels.end(), models.label(i)) == scope.labels.end())
      continue;
    const SharedPayload& payload = models.payload(i);
    admitted[i] = std::all_of(scope.filters.begin(), scope.filters.end(), [&](const auto& f) {
      return payload && payload->matches(f.first, f.second);
    });
  }
  return admitted;
}

const std::vector<std::string> kKeys = {"kind", "year", "title",   "licence", "ключ",  "名前",
                                        "",     "a:b",  "e\u0301", "é",       "price", "Kind"};
const std::vector<std::string> kLabels = {"cat", "dog", "", "Cat", "猫", "cat ", "c\u0301at"};
// Texts a filter compares with: how members write (numbers as nlohmann::json writes them, the
// words true, false and null) and texts that look like them but are strings, or are nothing.
const std::vector<std::string> kTexts = {"4",     "4.0",
                                         "true",  "false",
                                         "null",  "1e+100",
                                         "-0.0",  "0.1",
                                         "2020",  "",
                                         "CC-BY", "cc-by",
                                         "é",     "e\u0301",
                                         "日本",  "\xF0\x9F\x98\x80",
                                         "a:b",   std::string("x\0y", 3),
                                         "[1]",   "{\"a\":1}",
                                         "absent"};

class RandomPayloads {
 public:
  explicit RandomPayloads(unsigned seed) : rng_(seed) {}

  json value() {
    switch (pick(10)) {
      case 0:
        return json(pick(6));
      case 1:
        return json(4.0);
      case 2:
        return json(pick(2) == 0);
      case 3:
        return json(nullptr);
      case 4:
        return json(1e100);
      case 5:
        return json(-0.0);
      case 6:
        return json::array({1});
      case 7:
        return json{{"a", 1}};
      default:
        return json(kTexts[pick(kTexts.size())]);
    }
  }

  // An object of a few random members; `kind` always, if asked, as a schema would have it.
  SharedPayload payload(bool with_kind) {
    json object = json::object();
    if (with_kind) object["kind"] = kTexts[pick(4)];
    for (std::size_t n = pick(5); n > 0; --n) object[kKeys[pick(kKeys.size())]] = value();
    Result<SharedPayload> parsed = parse_payload(object.dump());
    EXPECT_TRUE(parsed);
    return parsed ? *parsed : nullptr;
  }

  std::string label() { return kLabels[pick(kLabels.size())]; }

  // Labels and filters drawn from the pools, or from a stored model's members (so that many
  // match), with members absent from every payload now and then.
  SearchScope scope(const ModelPages& models) {
    SearchScope scope;
    for (std::size_t n = pick(3); n > 0; --n) scope.labels.push_back(label());
    for (std::size_t n = pick(3); n > 0; --n) {
      const SharedPayload& p = models.payload(pick(models.size()));
      if (p && !p->fields.empty() && pick(3) > 0)
        scope.filters.push_back(p->fields[pick(p->fields.size())]);
      else
        scope.filters.emplace_back(pick(8) ? kKeys[pick(kKeys.size())] : "missing",
                                   kTexts[pick(kTexts.size())]);
    }
    return scope;
  }

  std::size_t pick(std::size_t n) {
    return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_);
  }

 private:
  std::mt19937 rng_;
};

// Scopes at random, each admitting as the model-by-model evaluation did; and some admit models.
void expect_same_admission(const ModelPages& models, RandomPayloads& random, int scopes) {
  std::size_t some = 0;
  for (int s = 0; s < scopes; ++s) {
    const SearchScope scope = random.scope(models);
    const std::vector<std::uint8_t> columns = admitted_models(models, scope);
    ASSERT_EQ(columns, admitted_by_payloads(models, scope)) << "scope " << s;
    some += std::size_t(std::count(columns.begin(), columns.end(), 1) > 0);
  }
  EXPECT_GT(some, std::size_t(scopes) / 4);
}

std::string id_of(std::size_t i) {
  char id[16];
  std::snprintf(id, sizeof id, "m%06zu", i);
  return id;
}

TEST(SearchScope, ColumnsAdmitAsThePayloadsDidOverRandomEdits) {
  RandomPayloads random(30);
  std::vector<std::string> ids, labels;
  std::vector<ChartSet> charts;
  std::vector<SharedPayload> payloads;
  for (std::size_t i = 0; i < 3000; ++i) {
    ids.push_back(id_of(i));
    labels.push_back(random.label());
    charts.push_back(tagged(int(i)));
    // The first pages' payloads all have `kind` (a column a model); later ones are sparse and
    // a fifth of their models have no payload.
    payloads.push_back(i < 1024 || random.pick(5) > 0 ? random.payload(i < 1024) : nullptr);
  }
  ModelPages models = ModelPages::from_sorted(ids, labels, charts, payloads);
  expect_same_admission(models, random, 400);
  for (int step = 0; step < 3000; ++step) {
    const std::string id = id_of(random.pick(4000));
    if (random.pick(5) > 0)
      models = models.with(id, random.label(), tagged(step),
                           random.pick(4) ? random.payload(random.pick(2) == 0) : nullptr);
    else
      models = models.without(id);
    if (step % 300 == 0) expect_same_admission(models, random, 40);
  }
  EXPECT_GT(models.page_count(), 12u);
  expect_same_admission(models, random, 400);
}

TEST(SearchScope, AKeyEveryModelHasIsAColumnOfCodesAndARareOneNamesItsModels) {
  std::vector<std::string> ids, labels;
  std::vector<ChartSet> charts;
  std::vector<SharedPayload> payloads;
  for (std::size_t i = 0; i < kModelsPerPage; ++i) {
    ids.push_back(id_of(i));
    labels.push_back(i % 2 ? "odd" : "even");
    charts.push_back(tagged(int(i)));
    json p = {{"bucket", i % 10}, {"copy", i}};
    if (i == 7) p["rare"] = "x";
    payloads.push_back(*parse_payload(p.dump()));
  }
  const ModelPages models = ModelPages::from_sorted(ids, labels, charts, payloads);
  ASSERT_EQ(models.page_count(), 1u);
  const PageFilterColumns& c = models.pages()[0]->filters;
  ASSERT_EQ(c.label_count, 2u);
  EXPECT_EQ(c.text(0), "even");
  EXPECT_EQ(c.text(1), "odd");
  ASSERT_EQ(c.keys.size(), 3u);  // bucket, copy, rare
  // bucket: 10 values and an entry a model, no slots; copy: 256 values; rare: one model, named.
  EXPECT_EQ(c.text(c.keys[0].text), "bucket");
  EXPECT_EQ(c.keys[0].value_count, 10u);
  EXPECT_EQ(c.keys[0].entry_count, kModelsPerPage);
  EXPECT_EQ(c.keys[0].slots, c.keys[1].codes);
  EXPECT_EQ(c.keys[1].value_count, kModelsPerPage);
  EXPECT_EQ(c.text(c.keys[2].text), "rare");
  ASSERT_EQ(c.keys[2].entry_count, 1u);
  EXPECT_EQ(c.codes[c.keys[2].slots], 7u);
  EXPECT_EQ(c.codes.size(), 3 * kModelsPerPage + 2);  // labels, bucket, copy, rare's entry and slot
  EXPECT_EQ(c.text_ends.size(), 2 + 1 + 10 + 1 + kModelsPerPage + 1 + 1);

  SearchScope scope;
  scope.labels = {"odd"};
  scope.filters = {{"bucket", "7"}};
  const std::vector<std::uint8_t> admitted = admitted_models(models, scope);
  for (std::size_t i = 0; i < kModelsPerPage; ++i)
    EXPECT_EQ(admitted[i], i % 10 == 7) << i;  // bucket 7 is odd
  scope.filters.emplace_back("rare", "x");
  const std::vector<std::uint8_t> rare = admitted_models(models, scope);
  EXPECT_EQ(std::count(rare.begin(), rare.end(), 1), 1);
}

}  // namespace
}  // namespace reebdex
