// SQLite failures as reebdex errors: "storage_corrupt" when SQLite says the file is damaged or
// not a database, "storage_busy" when another process holds its lock (worth retrying later),
// "storage_full" when the disk (or a size limit) is full (SQLITE_FULL: SQLite's unix VFS
// reports ENOSPC and short writes so), "storage_error" otherwise (I/O errors included), with
// SQLite's own message.
#pragma once

#include <string_view>

#include "core/base/result.h"

struct sqlite3;

namespace reebdex {

// `doing` says what failed ("inserting a chart"); the message is SQLite's text for `code`, or
// the connection's last error message when it is about this failure.
Error sqlite_error(sqlite3* db, int code, std::string_view doing);

}  // namespace reebdex
