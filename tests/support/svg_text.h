// Reading the SVG documents core draws, in their tests.
#pragma once

#include <string>

namespace reebdex::testing {

// How often `what` occurs in `text`, overlaps included.
inline int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace reebdex::testing
