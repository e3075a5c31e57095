// Where the reader executable (reebdex-reader, reader/main.cpp) is: the daemon starts it for
// every read of an asset format (reader_process.h). Looked up at each read, not cached: a
// package upgrade that replaces both executables is seen at the next read.
//
// In order: the environment variable REEBDEX_READER (a path); reebdex-reader in the folder of
// the running executable (/proc/self/exe: /usr/bin/reebdex beside /usr/bin/reebdex-reader,
// build/reebdex beside build/reebdex-reader); the build's own reader, whose path is compiled in
// (REEBDEX_BUILD_READER: the test executables live in build/tests/).
//
// Errors: "reader_missing" (none of them is an executable file).
#pragma once

#include <string>

#include "core/base/result.h"

namespace reebdex {

inline constexpr const char* kReaderName = "reebdex-reader";

Result<std::string> find_reader();

}  // namespace reebdex
