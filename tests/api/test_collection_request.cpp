// The body of POST /v1/collections (api/collection_request.h): what is accepted, and that every
// malformed body is an error value with its code, never an exception.
#include <gtest/gtest.h>

#include <string>

#include "api/collection_request.h"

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

TEST(CollectionRequest, DeepNestingIsAnErrorNotACrash) {
  const std::string deep = "{\"name\": \"a\", \"x\": " + std::string(100'000, '[') + "}";
  EXPECT_EQ(code_of(deep), "invalid_json");
}

}  // namespace
