// The body of POST /v1/collections (api/collection_request.h): what is accepted, and that every
// malformed body is an error value with its code, never an exception.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "api/collection_request.h"
#include "api/json_body.h"

namespace {

using namespace reebdex;

std::string code_of(std::string_view body) {
  const Result<CollectionRequest> request = parse_collection_request(body);
  return request ? "ok" : request.error().code;
}

TEST(CollectionRequest, ReadsTheNameAndIgnoresOtherMembers) {
  const Result<CollectionRequest> request =
      parse_collection_request(R"({"labels": [1, {"a": null}], "name": "\u00e9t\u00e9 shapes"})");
  ASSERT_TRUE(request) << request.error().message;
  EXPECT_EQ(request->name, "\xC3\xA9t\xC3\xA9 shapes");
}

TEST(CollectionRequest, NotAnObjectIsInvalidJson) {
  for (const char* body :
       {"", "{", "[\"name\"]", "\"shapes\"", "null", "{\"name\": \"a\"} x", "{\"name\": \"\xFF\"}"})
    EXPECT_EQ(code_of(body), "invalid_json") << body;
}

TEST(CollectionRequest, NameMissingNotAStringOrWithASlashIsInvalidName) {
  for (const char* body : {"{}", R"({"Name": "a"})", R"({"name": 5})", R"({"name": null})",
                           R"({"name": ["a"]})", R"({"name": "a/b"})"})
    EXPECT_EQ(code_of(body), "invalid_name") << body;
}

TEST(CollectionRequest, ReadsSettingsAsTheirTexts) {
  const Result<CollectionRequest> request = parse_collection_request(
      R"({"name": "c", "settings": {"persistence": 0.1, "max_vertices": 5000,
          "min_vertices": 1e3, "area_weight": false, "chart_metric": "l1"}})");
  ASSERT_TRUE(request) << request.error().message;
  // In the members' order as nlohmann::json keeps them (by name).
  const SettingTexts expected = {{"area_weight", "false"},
                                 {"chart_metric", "l1"},
                                 {"max_vertices", "5000"},
                                 {"min_vertices", "1000"},
                                 {"persistence", "0.1"}};
  EXPECT_EQ(request->settings, expected);
  // Applied to the defaults, they give exactly these values.
  CollectionSettings s;
  ASSERT_FALSE(set_settings(s, request->settings));
  EXPECT_EQ(s.analysis.signature.persistence_fraction, 0.1);
  EXPECT_EQ(s.analysis.min_vertices, 1000);
  EXPECT_FALSE(s.distance.area_weighted);
}

TEST(CollectionRequest, ABadSettingIsInvalidSettingNamingIt) {
  for (const auto& [body, named] : std::vector<std::pair<std::string, std::string>>{
           {R"({"name": "c", "settings": {"persistance": 0.1}})", "persistance"},
           {R"({"name": "c", "settings": {"persistence": "0.1"}})", "persistence"},
           {R"({"name": "c", "settings": {"max_vertices": 1.5}})", "max_vertices"},
           {R"({"name": "c", "settings": {"area_weight": 1}})", "area_weight"},
           {R"({"name": "c", "settings": {"chart_metric": 1}})", "chart_metric"},
           {R"({"name": "c", "settings": [1]})", "settings"}}) {
    const Result<CollectionRequest> request = parse_collection_request(body);
    ASSERT_FALSE(request) << body;
    EXPECT_EQ(request.error().code, "invalid_setting") << body;
    EXPECT_NE(request.error().message.find(named), std::string::npos) << request.error().message;
  }
  EXPECT_FALSE(parse_settings_request(R"({"name": "c"})"));
  EXPECT_EQ(parse_settings_request(R"({"settings": {"normalise": true}})").value(),
            (SettingTexts{{"normalise", "true"}}));
}

TEST(CollectionRequest, DeepNestingIsAnErrorNotACrash) {
  const std::string deep = "{\"name\": \"a\", \"x\": " + std::string(100'000, '[') + "}";
  EXPECT_EQ(code_of(deep), "invalid_json");
}

// Every JSON body's parser refuses nesting past kMaxJsonBodyDepth before parsing, naming the
// limit, and takes one at the limit.
TEST(CollectionRequest, EveryJsonBodyHasOneDepthLimit) {
  auto nested = [](int depth) {
    return "{\"name\": \"a\", \"collection\": \"c\", \"settings\": {}, \"x\": " +
           std::string(std::size_t(depth - 1), '[') + std::string(std::size_t(depth - 1), ']') +
           "}";
  };
  const std::string too_deep = nested(kMaxJsonBodyDepth + 1);
  auto error_of = [](const auto& result) { return result ? Error{} : result.error(); };
  for (const Error& e :
       {error_of(parse_collection_request(too_deep)), error_of(parse_settings_request(too_deep)),
        error_of(parse_alias_request(too_deep))}) {
    EXPECT_EQ(e.code, "invalid_json");
    EXPECT_NE(e.message.find(std::to_string(kMaxJsonBodyDepth)), std::string::npos) << e.message;
  }
  EXPECT_TRUE(parse_collection_request(nested(kMaxJsonBodyDepth)));
  EXPECT_TRUE(parse_alias_request(nested(kMaxJsonBodyDepth)));
  // A payload's own, smaller limit comes first.
  const Result<SharedPayload> payload =
      parse_payload_request("{\"payload\": " + nested(kMaxJsonBodyDepth + 1) + "}");
  ASSERT_FALSE(payload);
  EXPECT_EQ(payload.error().code, "invalid_payload");
}

// Many small values are bounded by the size limit, checked before the parse.
TEST(CollectionRequest, AJsonBodyOverItsSizeLimitIsRefusedUnparsed) {
  std::string many = "{\"name\": \"a\", \"x\": [";
  while (many.size() <= kMaxJsonBodyBytes) many += "0,";
  many += "0]}";
  const Result<CollectionRequest> request = parse_collection_request(many);
  ASSERT_FALSE(request);
  EXPECT_EQ(request.error().code, "body_too_large");
  EXPECT_EQ(json_body_limits(BodyLimits{}).max_bytes, kMaxJsonBodyBytes);
}

}  // namespace
