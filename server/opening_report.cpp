#include "server/opening_report.h"

#include <cstdio>

namespace reebdex {
namespace {

constexpr std::size_t kDamagedNamed = 10;

}  // namespace

void report_opening(const ModelIndex& index, const std::string& db, const std::string& command) {
  if (index.read_only() && !index.unwritable().empty())
    std::fprintf(stderr, "reebdex %s: %s cannot be written (%s): serving it read-only\n",
                 command.c_str(), db.c_str(), index.unwritable().c_str());
  if (!index.mended().empty())
    std::fprintf(stderr, "reebdex %s: %s: %s\n", command.c_str(), db.c_str(),
                 index.mended().c_str());
  std::size_t named = 0;
  for (const auto& collection : index.snapshot()->collections) {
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
