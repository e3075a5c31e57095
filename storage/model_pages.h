// A collection's models as its snapshot holds them (docs/storage.md, Snapshot pages): in id
// order (bytewise), cut into pages that are never modified once published. An edit copies the
// one page it changes and the list of page pointers, so a write into a collection of a million
// models copies a few hundred models, not a million; readers of the old snapshot keep theirs.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/matching/chart_set.h"
#include "core/matching/chart_set_pages.h"
#include "core/matching/summary_columns.h"
#include "storage/chart_arena.h"
#include "storage/model_payload.h"
#include "storage/page_filter_columns.h"

namespace reebdex {

// Models per page as a load cuts them; an insertion splits a page that reaches twice this.
constexpr std::size_t kModelsPerPage = 256;
// The summaries' rigid pivots (core/matching/rigid_pivots.h) are chosen by a load, from the whole
// collection, and again by a write each time a collection under this size doubles (their columns
// are then computed again for every model: a few milliseconds at this size); past it, they stay
// until the next load.
constexpr std::size_t kPivotsSettleAt = 4096;

struct SnapshotPage {
  SnapshotPage() = default;
  explicit SnapshotPage(std::shared_ptr<ChartArena> in)
      : arena(std::move(in)), charts(arena ? arena.get() : std::pmr::get_default_resource()) {}

  // What `charts` and their vectors are allocated from when a load placed them in a file
  // (storage/chart_arena.h); null for a page on the heap (any page a write made). First, so that
  // it is released last.
  std::shared_ptr<ChartArena> arena;
  std::vector<std::string> ids, labels;
  std::pmr::vector<ChartSet> charts;
  std::vector<SharedPayload> payloads;  // null where a model has none
  PageFilterColumns filters;            // of labels and payloads, built as the page is published
  SummaryColumns summary;               // of charts, row for row: ranking's first stage
  // The disks and annuli of `charts`, counted as the page is published: totals (/metrics, a
  // collection's view) read these, not every chart set, which would fault an arena's back in.
  std::size_t disks = 0, annuli = 0;
};

class ModelPages {
 public:
  ModelPages() = default;
  // Models already in id order, each present once; payloads empty when none has one. With an
  // arena, every page's chart sets are placed in it (storage/chart_arena.h).
  static ModelPages from_sorted(std::vector<std::string> ids, std::vector<std::string> labels,
                                std::vector<ChartSet> charts,
                                std::vector<SharedPayload> payloads = {},
                                std::shared_ptr<ChartArena> arena = nullptr);

  std::size_t size() const { return starts_.empty() ? 0 : starts_.back(); }
  const std::string& id(std::size_t position) const;
  const std::string& label(std::size_t position) const;
  const ChartSet& charts(std::size_t position) const;
  const SharedPayload& payload(std::size_t position) const;
  std::optional<std::size_t> position_of(const std::string& id) const;
  // The disks and annuli of every model, from the pages' counts (SnapshotPage::disks).
  std::size_t disk_count() const;
  std::size_t annulus_count() const;
  // Every id, in order (a copy: for reindexing and tests).
  std::vector<std::string> ids() const;
  // What ranking reads; positions are those of id() and charts().
  ChartSetPages chart_sets() const;
  std::size_t page_count() const { return pages_.size(); }
  // The pages in order, for what reads a column page by page (filters, catalog/search_scope).
  std::span<const std::shared_ptr<const SnapshotPage>> pages() const { return pages_; }

  // Copies that share every page but the one changed: the model inserted (or replacing the one
  // of the same id), or removed (unchanged if absent).
  ModelPages with(const std::string& id, const std::string& label, ChartSet charts,
                  SharedPayload payload = nullptr) const;
  ModelPages without(const std::string& id) const;

 private:
  std::pair<const SnapshotPage*, std::size_t> at(std::size_t position) const;
  // The page that holds id or would: the first whose last id is not below it (the last page
  // when id is above them all); pages_.size() when there are none.
  std::size_t page_for(const std::string& id) const;
  void restart();  // starts_ from pages_
  // Pivots chosen again from the models as they are, every page published with them.
  void choose_pivots();

  std::vector<std::shared_ptr<const SnapshotPage>> pages_;  // none empty
  std::vector<std::size_t> starts_;                         // pages_.size() + 1 entries
  std::shared_ptr<const RigidPivots> pivots_;               // of every page's summary
  std::size_t pivots_chosen_at_ = 0;                        // the model count they were chosen from
};

}  // namespace reebdex
