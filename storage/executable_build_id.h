// The GNU build id of the running executable (the linker's NT_GNU_BUILD_ID note, a hash of
// what it linked), as hex: what the charts companion records of the code that built its chart
// sets, so that another build (another way of building them from the rows, other checks) never
// reads one. "" when the executable has none.
#pragma once

#include <string>

namespace reebdex {

std::string executable_build_id();

}  // namespace reebdex
