// The daemon's own resident memory, for /metrics (process_resident_memory_bytes) and the soak.
#pragma once

#include <cstddef>

namespace reebdex {

// Resident set size of this process in bytes, from /proc/self/statm; 0 where it cannot be read.
std::size_t resident_memory_bytes();

// Of that, the pages of files (shared pages: the charts file beside the index, the program and
// its libraries), which the kernel can take back under pressure, unlike the rest; 0 where it
// cannot be read.
std::size_t resident_file_memory_bytes();

}  // namespace reebdex
