// Names of collections, aliases and models: 1..128 bytes of well-formed UTF-8 without control
// characters, one URL path segment (no '/', not "." or ".."); quotes, backslashes and SQL are
// fine (they are only ever bound parameters). Labels are printable UTF-8 as names, may be empty,
// and may hold slashes and dots.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "storage/name_validation.h"

namespace reebdex {
namespace {

TEST(NameValidation, AcceptsOrdinaryAndAwkwardNames) {
  for (const std::string& name : std::vector<std::string>{
           "a", "cat0", "a\\b", "...", ".hidden", "x'; DROP TABLE models; --", "日本語", "🐈 cat",
           "with space", "\"quoted\"", std::string(128, 'n')})
    EXPECT_FALSE(check_name(name, "model id")) << name;
}

TEST(NameValidation, ANameIsOnePathSegment) {
  for (const char* name : {"a/b", "/", "../../etc/passwd", ".", "..", "x/"}) {
    std::optional<Error> refused = check_name(name, "alias name");
    ASSERT_TRUE(refused) << name;
    EXPECT_EQ(refused->code, "invalid_name");
    EXPECT_NE(refused->message.find("alias name"), std::string::npos) << refused->message;
    // Stored by an earlier version: still usable (read, deleted).
    EXPECT_FALSE(check_existing_name(name, "alias name")) << name;
  }
  for (const char* label : {"a/b", ".", "..", "../x"}) EXPECT_FALSE(check_label(label)) << label;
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

TEST(NameValidation, Utf8WellFormedness) {
  EXPECT_TRUE(is_utf8(""));
  EXPECT_TRUE(is_utf8("plain"));
  EXPECT_TRUE(is_utf8("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x90\x88"));
  EXPECT_FALSE(is_utf8("\xC3"));              // cut short
  EXPECT_FALSE(is_utf8("\xC0\xAF"));          // overlong '/'
  EXPECT_FALSE(is_utf8("\xED\xA0\x80"));      // surrogate
  EXPECT_FALSE(is_utf8("\xF4\x90\x80\x80"));  // past U+10FFFF
  EXPECT_FALSE(is_utf8("\xFF"));
  EXPECT_FALSE(is_utf8("a\x80"));
}

// Issue 10, item 7: characters that disguise a name when it is shown (a right-to-left override
// makes "cat\u202Egpj.exe" read "catexe.jpg") are refused in names, ids and labels.
TEST(NameValidation, RefusesBidiControlsSeparatorsBomAndNoncharacters) {
  for (const char* name : {
           "cat\xE2\x80\xAEgpj.exe",  // U+202E RIGHT-TO-LEFT OVERRIDE
           "a\xE2\x80\x8F"
           "b",  // U+200F RIGHT-TO-LEFT MARK
           "a\xE2\x81\xA6"
           "b",  // U+2066 LEFT-TO-RIGHT ISOLATE
           "a\xD8\x9C"
           "b",  // U+061C ARABIC LETTER MARK
           "line\xE2\x80\xA8"
           "break",                  // U+2028 LINE SEPARATOR
           "para\xE2\x80\xA9graph",  // U+2029 PARAGRAPH SEPARATOR
           "\xEF\xBB\xBF"
           "bom",                // U+FEFF BYTE ORDER MARK
           "x\xEF\xBF\xBF",      // U+FFFF
           "x\xEF\xBF\xBE",      // U+FFFE
           "x\xEF\xB7\x90",      // U+FDD0
           "x\xF0\x9F\xBF\xBF",  // U+1FFFF
       }) {
    EXPECT_TRUE(check_name(name, "model id")) << name;
    EXPECT_TRUE(check_label(name)) << name;
  }
  // Their neighbours stay allowed: U+2027, U+202F (narrow no-break space), U+FFFD, U+FDF0.
  for (const char* name : {"a\xE2\x80\xA7"
                           "b",
                           "a\xE2\x80\xAF"
                           "b",
                           "a\xEF\xBF\xBD"
                           "b",
                           "a\xEF\xB7\xB0"
                           "b"})
    EXPECT_FALSE(check_name(name, "model id")) << name;
}

}  // namespace
}  // namespace reebdex
