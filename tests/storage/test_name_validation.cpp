// Names of collections and models: 1..128 bytes of well-formed UTF-8 without control
// characters; slashes, quotes and SQL are fine (they are only ever bound parameters). Labels
// follow the same rules but may be empty.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "storage/name_validation.h"

namespace reebdex {
namespace {

TEST(NameValidation, AcceptsOrdinaryAndAwkwardNames) {
  for (const std::string& name : std::vector<std::string>{
           "a", "cat0", "a/b", "../../etc/passwd", "x'; DROP TABLE models; --", "日本語", "🐈 cat",
           "with space", "\"quoted\"", std::string(128, 'n')})
    EXPECT_FALSE(check_name(name, "model id")) << name;
}

TEST(NameValidation, RefusesEmptyAndLongNames) {
  std::optional<Error> empty = check_name("", "collection name");
  ASSERT_TRUE(empty);
  EXPECT_EQ(empty->code, "invalid_name");
  EXPECT_NE(empty->message.find("collection name"), std::string::npos);
  std::optional<Error> long_name = check_name(std::string(129, 'n'), "model id");
  ASSERT_TRUE(long_name);
  EXPECT_EQ(long_name->code, "invalid_name");
  // 43 three-byte characters are 129 bytes: the limit is on bytes, not characters.
  std::string kana;
  for (int i = 0; i < 43; ++i) kana += "日";
  EXPECT_TRUE(check_name(kana, "model id"));
  EXPECT_FALSE(check_name(kana.substr(3), "model id"));
}

TEST(NameValidation, RefusesControlCharacters) {
  for (const std::string& name :
       {std::string("a\nb"), std::string("tab\t"), std::string("nul\0x", 5), std::string("\x7f"),
        std::string("\x1b[31m"), std::string("c1 \xc2\x85 next line")})
    EXPECT_TRUE(check_name(name, "model id")) << name;
}

TEST(NameValidation, RefusesMalformedUtf8) {
  for (const std::string& name : {
           std::string("\x80"),              // a lone continuation byte
           std::string("\xe6\x97"),          // a truncated three-byte sequence
           std::string("\xc0\xaf"),          // an overlong '/'
           std::string("\xe0\x80\xaf"),      // another overlong '/'
           std::string("\xed\xa0\x80"),      // a UTF-16 surrogate
           std::string("\xf4\x90\x80\x80"),  // past U+10FFFF
           std::string("\xff"),
       })
    EXPECT_TRUE(check_name(name, "model id")) << name;
}

TEST(NameValidation, LabelsMayBeEmptyButNotControl) {
  EXPECT_FALSE(check_label(""));
  EXPECT_FALSE(check_label("horse"));
  ASSERT_TRUE(check_label("a\rb"));
  EXPECT_EQ(check_label("a\rb")->code, "invalid_name");
  EXPECT_TRUE(check_label(std::string(129, 'l')));
}

}  // namespace
}  // namespace reebdex
