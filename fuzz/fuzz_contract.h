// What every fuzz target checks besides the sanitizers: a broken promise of the code under test
// (a documented postcondition, an undocumented error code) aborts with a message, so that
// libFuzzer saves the input as a crash like any other.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <string_view>

namespace reebdex {

inline void fuzz_require(bool holds, const char* promise) {
  if (holds) return;
  std::fprintf(stderr, "fuzz contract broken: %s\n", promise);
  std::abort();
}

inline bool is_one_of(std::string_view code, std::initializer_list<std::string_view> codes) {
  for (std::string_view c : codes)
    if (c == code) return true;
  return false;
}

}  // namespace reebdex
