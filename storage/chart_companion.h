// The charts companion: every collection's models as a load builds them (ids, labels, payloads,
// chart sets, the damaged models and why), in a file beside the index, so that a start copies
// them into place instead of reading, checking and building every chart row (docs/storage.md,
// The charts companion). It is trusted only for the index generation it was written at
// (storage/index_generation.h): any write to a table the load reads changes the generation, so a
// companion that does not name the index's current one is not read. Each record has its CRC-32;
// a record that does not hold refuses the whole file, and the load reads SQLite instead.
#pragma once

#include <sys/types.h>

#include <atomic>
#include <cstdint>
#include <map>
#include <memory_resource>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "storage/model_index.h"

namespace reebdex {

// "<index file's name>.reebdex-charts" in its directory; "" for an index in memory.
std::string chart_companion_path(const std::string& index_path);

struct CompanionCollection {
  std::vector<std::string> ids, labels;
  std::vector<ChartSet> charts;
  std::vector<SharedPayload> payloads;  // null where a model has none
  std::vector<DamagedModel> damaged;
};

class ChartCompanion {
 public:
  // The companion at `path` if it was written at `generation` by this build of reebdex (its
  // schema version and executable's build id: another build may build chart sets otherwise),
  // its header and its collections' headers checked (not yet their models); "companion_stale"
  // when there is none, or it is not a regular file, or of another generation, build or format,
  // "storage_corrupt" when a header does not hold.
  static Result<ChartCompanion> open(const std::string& path, std::int64_t generation);
  ChartCompanion(ChartCompanion&& other) noexcept;
  ChartCompanion& operator=(ChartCompanion&&) = delete;
  ChartCompanion(const ChartCompanion&) = delete;
  ChartCompanion& operator=(const ChartCompanion&) = delete;
  ~ChartCompanion();

  std::size_t collection_count() const { return sections_.size(); }
  // The models of collection `uid` as they were written, each record's CRC-32 checked and its
  // chart set allocated from `resource`; "companion_stale" for a collection it does not have, or
  // had at other settings or with another count of `models` (damaged ones included),
  // "storage_corrupt" for a record that does not hold. Its pages leave
  // the process once read (they stay in the page cache).
  Result<CompanionCollection> collection(const std::string& uid, std::int64_t settings_generation,
                                         std::int64_t models,
                                         std::pmr::memory_resource* resource) const;

 private:
  struct Section {
    std::int64_t settings_generation = 0;
    std::uint64_t models = 0, damaged = 0;
    std::size_t begin = 0, end = 0;  // its records, in bytes from the file's start
  };
  ChartCompanion(std::string path, const char* base, std::size_t size)
      : path_(std::move(path)), base_(base), size_(size) {}

  std::string path_;
  const char* base_ = nullptr;
  std::size_t size_ = 0;
  std::map<std::string, Section> sections_;  // by collection uid
};

// Writes the companion of `snapshot`, whose rows are those of `generation`, to `path`: into a
// file beside it, synced, then renamed over it, so that a crash leaves the old companion or the
// new one, never a part, with `mode` (the index's). Returns its size; "cancelled" (and no file)
// once `stop` is set, "io_error" when the file cannot be written or the disk has not twice its
// size free: the temporary file is removed.
Result<std::size_t> write_chart_companion(const IndexSnapshot& snapshot, std::int64_t generation,
                                          const std::string& path, mode_t mode,
                                          const std::atomic<bool>& stop);

}  // namespace reebdex
