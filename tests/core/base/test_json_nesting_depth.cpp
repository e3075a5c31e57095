// The nesting depth of JSON text, found without parsing (a megabyte of '[' costs nothing).
#include <gtest/gtest.h>

#include <string>

#include "core/base/json_nesting_depth.h"

namespace reebdex {
namespace {

TEST(JsonNestingDepth, CountsArraysAndObjectsNotBracketsInStrings) {
  EXPECT_EQ(json_nesting_depth("1"), 0);
  EXPECT_EQ(json_nesting_depth("{\"a\":[1,{\"b\":[]}]}"), 4);
  EXPECT_EQ(json_nesting_depth("[\"[[[[\\\"[[\"]"), 1);
  EXPECT_EQ(json_nesting_depth(std::string(1'000'000, '[')), 1'000'000);
}

}  // namespace
}  // namespace reebdex
