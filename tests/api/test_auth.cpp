// Keys: who may call what (api/auth.h), bearer parsing, constant-time comparison, key files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "api/auth.h"
#include "storage/model_index.h"

namespace {

using reebdex::Access;
using reebdex::ApiKeys;

std::string check(const ApiKeys& keys, Access access, const std::string& header) {
  const auto refused = keys.check(access, header);
  return refused ? refused->code : "ok";
}

TEST(Auth, NoKeysMeansOpen) {
  const ApiKeys keys;
  EXPECT_FALSE(keys.any());
  for (Access a : {Access::open, Access::read, Access::write}) EXPECT_EQ(check(keys, a, ""), "ok");
}

TEST(Auth, BothKeys) {
  const ApiKeys keys("admin-key", "search-key");
  EXPECT_EQ(check(keys, Access::open, ""), "ok");
  EXPECT_EQ(check(keys, Access::read, ""), "unauthorized");
  EXPECT_EQ(check(keys, Access::read, "Bearer wrong"), "forbidden");
  EXPECT_EQ(check(keys, Access::read, "Bearer search-key"), "ok");
  EXPECT_EQ(check(keys, Access::read, "Bearer admin-key"), "ok");
  EXPECT_EQ(check(keys, Access::write, ""), "unauthorized");
  EXPECT_EQ(check(keys, Access::write, "Bearer search-key"), "forbidden");
  EXPECT_EQ(check(keys, Access::write, "Bearer admin-key"), "ok");
  EXPECT_EQ(check(keys, Access::write, "Basic admin-key"), "unauthorized");
  EXPECT_EQ(check(keys, Access::write, "Bearer admin-key2"), "forbidden");
  EXPECT_EQ(check(keys, Access::write, "Bearer admin-ke"), "forbidden");
}

TEST(Auth, OnlyAnAdminKeyLeavesReadsOpen) {
  const ApiKeys keys("admin-key", "");
  EXPECT_EQ(check(keys, Access::read, ""), "ok");
  EXPECT_EQ(check(keys, Access::write, ""), "unauthorized");
  EXPECT_EQ(check(keys, Access::write, "Bearer admin-key"), "ok");
}

TEST(Auth, OnlyASearchKeyIsReadOnly) {
  const ApiKeys keys("", "search-key");
  EXPECT_EQ(check(keys, Access::read, "Bearer search-key"), "ok");
  EXPECT_EQ(check(keys, Access::write, "Bearer search-key"), "forbidden");
  EXPECT_EQ(check(keys, Access::write, "Bearer anything"), "forbidden");
  EXPECT_EQ(check(keys, Access::write, ""), "forbidden");  // no key would help
}

// Presented keys are hashed and compared digest to digest over all 32 bytes: a key one byte off
// at its very end, a prefix or an extension of a key, and the key's own stored digest are all
// refused, for the longest key allowed too.
TEST(Auth, KeysAreComparedAsFullDigests) {
  const std::string admin(reebdex::kMaxKeyBytes, 'a'), search = "s" + std::string(63, 'e');
  const ApiKeys keys(admin, search);
  for (const std::string& key : {admin, search}) {
    std::string last_byte_off = key;
    last_byte_off.back() ^= 1;
    const std::string wrong[] = {last_byte_off, key.substr(0, key.size() - 1), key + "a", key + key,
                                 key.substr(1), reebdex::sha256_hex(key)};
    for (const std::string& w : wrong)
      EXPECT_EQ(check(keys, Access::read, "Bearer " + w), "forbidden") << w.size();
    EXPECT_EQ(check(keys, Access::read, "Bearer " + key), "ok");
  }
  EXPECT_EQ(check(keys, Access::write, "Bearer " + search), "forbidden");
}

// Issue 10, item 7: presented keys are hashed as a block of fixed size (so a longer key takes no
// longer to check). The block keeps the key's true length, so a presented key that shares the
// first kMaxKeyBytes bytes of a configured key but goes on is refused; configured keys longer
// than the block are refused where they are read, and fail closed if they get through.
TEST(Auth, FixedSizeDigestKeepsLongKeysApart) {
  const std::string key(reebdex::kMaxKeyBytes, 'k');
  const ApiKeys keys(key, "");
  EXPECT_EQ(check(keys, Access::write, "Bearer " + key), "ok");
  EXPECT_EQ(check(keys, Access::write, "Bearer " + key + "k"), "forbidden");
  EXPECT_EQ(check(keys, Access::write, "Bearer " + key + std::string(100000, 'x')), "forbidden");
  EXPECT_TRUE(reebdex::check_key(key + "k", "REEBDEX_ADMIN_KEY"));
  EXPECT_FALSE(reebdex::check_key(key, "REEBDEX_ADMIN_KEY"));
  const std::string too_long = key + "k";
  const ApiKeys closed(too_long, "");
  EXPECT_EQ(check(closed, Access::write, "Bearer " + too_long), "forbidden");
  EXPECT_EQ(check(closed, Access::write, "Bearer " + key), "forbidden");
}

TEST(Auth, BearerToken) {
  using reebdex::bearer_token;
  EXPECT_EQ(bearer_token("Bearer abc").value_or("-"), "abc");
  EXPECT_EQ(bearer_token("  bearer \t abc  ").value_or("-"), "abc");
  EXPECT_EQ(bearer_token("BEARER abc").value_or("-"), "abc");
  EXPECT_FALSE(bearer_token("Bearer"));
  EXPECT_FALSE(bearer_token("Bearer   "));
  EXPECT_FALSE(bearer_token("Bearerabc"));
  EXPECT_FALSE(bearer_token("Basic abc"));
  EXPECT_FALSE(bearer_token(""));
}

TEST(Auth, ConstantTimeEqual) {
  using reebdex::constant_time_equal;
  EXPECT_TRUE(constant_time_equal("", ""));
  EXPECT_TRUE(constant_time_equal("abc", "abc"));
  EXPECT_FALSE(constant_time_equal("abc", "abd"));
  EXPECT_FALSE(constant_time_equal("abc", "ab"));
  EXPECT_FALSE(constant_time_equal(std::string("a\0b", 3), std::string("a\0c", 3)));
}

TEST(Auth, KeyFiles) {
  const std::string path = ::testing::TempDir() + "/reebdex-key-" + std::to_string(::getpid());
  std::ofstream(path) << "  s3cret key \n\n";
  EXPECT_EQ(reebdex::read_key_file(path).value(), "s3cret key");
  std::ofstream(path) << " \n";
  EXPECT_EQ(reebdex::read_key_file(path).error().code, "invalid_parameter");
  std::filesystem::remove(path);
  EXPECT_EQ(reebdex::read_key_file(path).error().code, "io_error");
}

}  // namespace
