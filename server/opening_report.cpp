#include "server/opening_report.h"

#include <cstdio>

namespace reebdex {
namespace {

constexpr std::size_t kDamagedNamed = 10;

// A load that could not place a collection's charts beside the index (an unwritable directory,
// a full disk) kept them on the heap: the daemon's own memory then holds them, which the
// operator sizing the machine should know.
void report_charts_on_heap(const CollectionSnapshot& c, const std::string& command) {
  if (c.models.page_count() == 0 || !c.models.pages().front()->arena) return;
  const ChartArenaUse use = c.models.pages().front()->arena->use();
  if (use.heap_reason.empty()) return;
  std::fprintf(stderr,
               "reebdex %s: collection %s: %zu KiB of its charts are on the heap, not in a file "
               "beside the index (%s)\n",
               command.c_str(), c.name.c_str(), use.heap_bytes >> 10, use.heap_reason.c_str());
}

}  // namespace

void report_opening(const ModelIndex& index, const std::string& db, const std::string& command) {
  if (index.read_only() && !index.unwritable().empty())
    std::fprintf(stderr, "reebdex %s: %s cannot be written (%s): serving it read-only\n",
                 command.c_str(), db.c_str(), index.unwritable().c_str());
  if (!index.mended().empty())
    std::fprintf(stderr, "reebdex %s: %s: %s\n", command.c_str(), db.c_str(),
                 index.mended().c_str());
  if (command == "serve" && index.loaded_from_companion())
    std::fprintf(stderr, "reebdex serve: %s: its models read from the charts companion\n",
                 db.c_str());
  else if (command == "serve" && !index.companion_refused().empty())
    std::fprintf(stderr,
                 "reebdex serve: %s: its models read from its rows (the charts companion: %s)\n",
                 db.c_str(), index.companion_refused().c_str());
  std::size_t named = 0;
  for (const auto& collection : index.snapshot()->collections) {
    report_charts_on_heap(*collection, command);
    if (collection->damage_count() == 0) continue;
    std::fprintf(stderr,
                 "reebdex %s: collection %s: %lld damaged models left out of ranking "
                 "(a reindex rebuilds them from their meshes)\n",
                 command.c_str(), collection->name.c_str(),
                 static_cast<long long>(collection->damage_count()));
    for (const DamagedModel& d : collection->damaged)
      if (named++ < kDamagedNamed)
        std::fprintf(stderr, "  %s: %s\n", d.id.c_str(), d.reason.c_str());
    if (collection->lost_models > 0)
      std::fprintf(stderr, "  %lld models whose rows are lost\n",
                   static_cast<long long>(collection->lost_models));
  }
}

}  // namespace reebdex
