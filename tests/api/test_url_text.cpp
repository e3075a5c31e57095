// Path segments, ids and log text at the HTTP edge (api/url_text.h).
#include <gtest/gtest.h>

#include "api/url_text.h"

namespace {

using namespace reebdex;

TEST(UrlText, PercentEncodesAllButUnreserved) {
  EXPECT_EQ(percent_encode_segment("abc-._~XYZ09"), "abc-._~XYZ09");
  EXPECT_EQ(percent_encode_segment("a b/c?d%"), "a%20b%2Fc%3Fd%25");
  EXPECT_EQ(percent_encode_segment("caf\xC3\xA9"), "caf%C3%A9");
}

TEST(UrlText, EncodedSlashOnlyCountsInThePath) {
  EXPECT_TRUE(target_has_encoded_slash("/v1/collections/a%2Fb"));
  EXPECT_TRUE(target_has_encoded_slash("/v1/collections/a%2fb/models"));
  EXPECT_FALSE(target_has_encoded_slash("/v1/collections/a%252Fb"));
  EXPECT_FALSE(target_has_encoded_slash("/v1/collections/a?id=x%2Fy"));
  EXPECT_FALSE(target_has_encoded_slash("/v1/collections/%2"));
}

TEST(UrlText, Ids) {
  EXPECT_FALSE(invalid_id_reason("cat0"));
  EXPECT_FALSE(invalid_id_reason("chat \xC3\xBC"));
  EXPECT_TRUE(invalid_id_reason(""));
  EXPECT_TRUE(invalid_id_reason("a/b"));
  // Dot segments, which clients resolve away, and what storage would refuse after the analysis.
  EXPECT_TRUE(invalid_id_reason("."));
  EXPECT_TRUE(invalid_id_reason(".."));
  EXPECT_FALSE(invalid_id_reason("..."));
  EXPECT_FALSE(invalid_id_reason("a\\b\\.."));
  EXPECT_TRUE(invalid_id_reason("\xFF"));
  EXPECT_TRUE(invalid_id_reason(std::string("a\0b", 3)));
  EXPECT_TRUE(invalid_id_reason(std::string(129, 'i')));
  EXPECT_FALSE(invalid_id_reason(std::string(128, 'i')));
  EXPECT_TRUE(reebdex::invalid_segment_reason("..", "a collection name"));
}

// Log lines never show a query: a client may put a key there.
TEST(UrlText, TargetsForLogsDropTheQuery) {
  using reebdex::target_for_log;
  EXPECT_EQ(target_for_log("/v1/collections"), "/v1/collections");
  EXPECT_EQ(target_for_log("/v1/collections?key=secret"), "/v1/collections?...");
  EXPECT_EQ(target_for_log("/v1/x?"), "/v1/x?...");
}

TEST(UrlText, PrintableForLogs) {
  EXPECT_EQ(printable("/v1/x?y=1", 100), "/v1/x?y=1");
  EXPECT_EQ(printable("a b\n\xC3\xA9", 100), "a%20b%0A%C3%A9");
  EXPECT_EQ(printable("abcdef", 3), "abc...");
}

}  // namespace
