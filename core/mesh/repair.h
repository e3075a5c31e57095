// A change made to a mesh on its way to analysis (a repair, a simplification, a wrap, primitives
// a reader left out), reported with the model so that a user sees what was analysed.
#pragma once

#include <string>

namespace reebdex {

struct Repair {
  std::string kind;  // stable, snake_case: "filled_holes", "wrapped", ...
  int count;
  std::string message;
};

}  // namespace reebdex
