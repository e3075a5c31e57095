// `reebdex restore SNAPSHOT --db FILE`: puts a snapshot in place of an index file, safely
// (storage/index_restore.h): checked first, never while a daemon holds the file, and the file it
// replaces moved aside with its WAL rather than left for SQLite to replay into the snapshot.
#include <cstdio>
#include <optional>

#include "server/command_app.h"
#include "server/commands.h"
#include "storage/index_restore.h"

namespace reebdex {
namespace {

struct RestoreArguments {
  std::string snapshot, db;
};

std::optional<int> parse_restore_arguments(int argc, char** argv, RestoreArguments& args) {
  CommandApp app("restore",
                 "Replace an index file by a snapshot (POST /v1/snapshot's file, or a copy of a "
                 "stopped daemon's index). Stop the daemon first.");
  add_required(app, "SNAPSHOT", args.snapshot, "", "the snapshot file");
  add_required(app, "--db", args.db, "FILE", "the index file to replace (or create)");
  return app.parse_line(argc, argv);
}

}  // namespace

int run_restore_command(int argc, char** argv) {
  RestoreArguments args;
  if (auto exit_code = parse_restore_arguments(argc, argv, args)) return *exit_code;
  Result<RestoreReport> report = restore_index(args.snapshot, args.db);
  if (!report) {
    std::fprintf(stderr, "reebdex restore: %s (%s)\n", report.error().message.c_str(),
                 report.error().code.c_str());
    return 1;
  }
  std::fprintf(stderr, "reebdex restore: %s now holds %s: %lld collections, %lld models\n",
               args.db.c_str(), args.snapshot.c_str(), static_cast<long long>(report->collections),
               static_cast<long long>(report->models));
  for (const std::string& moved : report->moved_aside)
    std::fprintf(stderr, "  moved aside: %s\n", moved.c_str());
  return 0;
}

}  // namespace reebdex
