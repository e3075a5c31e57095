#include "storage/model_pages.h"

#include <algorithm>
#include <atomic>
#include <new>

#include "core/base/parallel_for.h"

namespace reebdex {
namespace {

std::shared_ptr<SnapshotPage> page_of(const SnapshotPage& from, std::size_t begin,
                                      std::size_t end) {
  auto page = std::make_shared<SnapshotPage>();
  page->ids.assign(from.ids.begin() + std::ptrdiff_t(begin),
                   from.ids.begin() + std::ptrdiff_t(end));
  page->labels.assign(from.labels.begin() + std::ptrdiff_t(begin),
                      from.labels.begin() + std::ptrdiff_t(end));
  page->charts.assign(from.charts.begin() + std::ptrdiff_t(begin),
                      from.charts.begin() + std::ptrdiff_t(end));
  page->payloads.assign(from.payloads.begin() + std::ptrdiff_t(begin),
                        from.payloads.begin() + std::ptrdiff_t(end));
  return page;
}

// The page as readers get it: complete, with the columns its filters read and the summary
// ranking's first stage reads; it is never modified after.
std::shared_ptr<const SnapshotPage> published(std::shared_ptr<SnapshotPage> page,
                                              const std::shared_ptr<const RigidPivots>& pivots) {
  page->filters = page_filter_columns(page->labels, page->payloads);
  page->summary = SummaryColumns(page->charts, pivots);
  page->disks = page->annuli = 0;
  for (const ChartSet& s : page->charts) {
    page->disks += s.disks.size();
    page->annuli += s.annuli.size();
  }
  return page;
}

}  // namespace

ModelPages ModelPages::from_sorted(std::vector<std::string> ids, std::vector<std::string> labels,
                                   std::vector<ChartSet> charts,
                                   std::vector<SharedPayload> payloads,
                                   std::shared_ptr<ChartArena> arena) {
  payloads.resize(ids.size());
  ModelPages out;
  out.pivots_ = RigidPivots::chosen_from(charts);
  out.pivots_chosen_at_ = ids.size();
  std::vector<std::shared_ptr<SnapshotPage>> pages;
  for (std::size_t begin = 0; begin < ids.size(); begin += kModelsPerPage) {
    const std::size_t end = std::min(ids.size(), begin + kModelsPerPage);
    auto page = std::make_shared<SnapshotPage>(arena);
    page->charts.reserve(end - begin);
    for (std::size_t i = begin; i < end; ++i) {
      page->ids.push_back(std::move(ids[i]));
      page->labels.push_back(std::move(labels[i]));
      // A set built elsewhere is copied in (those of a load are placed as they are built).
      if (arena && charts[i].disks.get_allocator().resource() != arena.get())
        page->charts.push_back(placed_in(charts[i], arena.get()));
      else
        page->charts.push_back(std::move(charts[i]));
      page->payloads.push_back(std::move(payloads[i]));
    }
    pages.push_back(std::move(page));
  }
  // The columns of a page depend on it alone: built on every core (a load of a million models
  // spent seconds here on one). Reading the charts to summarise them maps an arena's pages into
  // the process again: released every kPagesPublishedAtOnce, so that a load's peak holds a part
  // of the charts, not all of them.
  constexpr std::size_t kPagesPublishedAtOnce = 256;
  out.pages_.resize(pages.size());
  std::atomic<bool> out_of_memory = false;
  for (std::size_t first = 0; first < pages.size(); first += kPagesPublishedAtOnce) {
    const std::size_t n = std::min(kPagesPublishedAtOnce, pages.size() - first);
    parallel_for(n, 0, [&](std::size_t i) {
      try {
        out.pages_[first + i] = published(std::move(pages[first + i]), out.pivots_);
      } catch (const std::bad_alloc&) {
        out_of_memory = true;  // nothing may leave a thread: thrown again on the caller's
      }
    });
    if (arena) arena->release_written();
  }
  if (out_of_memory) throw std::bad_alloc();
  out.restart();
  return out;
}

void ModelPages::choose_pivots() {
  pivots_ = RigidPivots::chosen_from(
      size(), [this](std::size_t i) { return std::span<const float>(charts(i).rigid); });
  pivots_chosen_at_ = size();
  for (auto& page : pages_) page = published(page_of(*page, 0, page->ids.size()), pivots_);
}

void ModelPages::restart() {
  starts_.assign(1, 0);
  starts_.reserve(pages_.size() + 1);
  for (const auto& page : pages_) starts_.push_back(starts_.back() + page->ids.size());
}

std::pair<const SnapshotPage*, std::size_t> ModelPages::at(std::size_t position) const {
  const auto after = std::upper_bound(starts_.begin(), starts_.end() - 1, position);
  const std::size_t page = std::size_t(after - starts_.begin()) - 1;
  return {pages_[page].get(), position - starts_[page]};
}

const std::string& ModelPages::id(std::size_t position) const {
  const auto [page, slot] = at(position);
  return page->ids[slot];
}

const std::string& ModelPages::label(std::size_t position) const {
  const auto [page, slot] = at(position);
  return page->labels[slot];
}

const ChartSet& ModelPages::charts(std::size_t position) const {
  const auto [page, slot] = at(position);
  return page->charts[slot];
}

const SharedPayload& ModelPages::payload(std::size_t position) const {
  const auto [page, slot] = at(position);
  return page->payloads[slot];
}

std::size_t ModelPages::page_for(const std::string& id) const {
  if (pages_.empty()) return 0;
  const auto found = std::lower_bound(pages_.begin(), pages_.end(), id,
                                      [](const std::shared_ptr<const SnapshotPage>& p,
                                         const std::string& i) { return p->ids.back() < i; });
  return std::min(std::size_t(found - pages_.begin()), pages_.size() - 1);
}

std::optional<std::size_t> ModelPages::position_of(const std::string& id) const {
  const std::size_t page = page_for(id);
  if (page == pages_.size()) return std::nullopt;
  const std::vector<std::string>& ids = pages_[page]->ids;
  const auto at = std::lower_bound(ids.begin(), ids.end(), id);
  if (at == ids.end() || *at != id) return std::nullopt;
  return starts_[page] + std::size_t(at - ids.begin());
}

std::size_t ModelPages::disk_count() const {
  std::size_t n = 0;
  for (const auto& page : pages_) n += page->disks;
  return n;
}

std::size_t ModelPages::annulus_count() const {
  std::size_t n = 0;
  for (const auto& page : pages_) n += page->annuli;
  return n;
}

std::vector<std::string> ModelPages::ids() const {
  std::vector<std::string> out;
  out.reserve(size());
  for (const auto& page : pages_) out.insert(out.end(), page->ids.begin(), page->ids.end());
  return out;
}

ChartSetPages ModelPages::chart_sets() const {
  std::vector<ChartSetPage> pages;
  pages.reserve(pages_.size());
  for (const auto& page : pages_) pages.push_back({page->charts, &page->summary});
  return ChartSetPages(std::move(pages));
}

ModelPages ModelPages::with(const std::string& id, const std::string& label, ChartSet charts,
                            SharedPayload payload) const {
  ModelPages out;
  if (pages_.empty()) {
    auto page = std::make_shared<SnapshotPage>();
    page->ids.push_back(id);
    page->labels.push_back(label);
    page->charts.push_back(std::move(charts));
    page->payloads.push_back(std::move(payload));
    out.pages_.push_back(published(std::move(page), nullptr));
    out.restart();
    out.choose_pivots();
    return out;
  }
  const std::size_t p = page_for(id);
  const SnapshotPage& before = *pages_[p];
  const std::size_t slot =
      std::size_t(std::lower_bound(before.ids.begin(), before.ids.end(), id) - before.ids.begin());
  const bool replace = slot < before.ids.size() && before.ids[slot] == id;
  auto page = page_of(before, 0, before.ids.size());
  const auto where = [&](auto& v) { return v.begin() + std::ptrdiff_t(slot); };
  if (replace) {
    page->labels[slot] = label;
    page->charts[slot] = std::move(charts);
    page->payloads[slot] = std::move(payload);
  } else {
    page->ids.insert(where(page->ids), id);
    page->labels.insert(where(page->labels), label);
    page->charts.insert(where(page->charts), std::move(charts));
    page->payloads.insert(where(page->payloads), std::move(payload));
  }
  out.pages_.reserve(pages_.size() + 1);
  out.pages_.insert(out.pages_.end(), pages_.begin(), pages_.begin() + std::ptrdiff_t(p));
  if (page->ids.size() >= 2 * kModelsPerPage) {  // split, so that a page's copy stays small
    const std::size_t half = page->ids.size() / 2;
    out.pages_.push_back(published(page_of(*page, 0, half), pivots_));
    out.pages_.push_back(published(page_of(*page, half, page->ids.size()), pivots_));
  } else {
    out.pages_.push_back(published(std::move(page), pivots_));
  }
  out.pages_.insert(out.pages_.end(), pages_.begin() + std::ptrdiff_t(p + 1), pages_.end());
  out.restart();
  out.pivots_ = pivots_;
  out.pivots_chosen_at_ = pivots_chosen_at_;
  if (out.size() < kPivotsSettleAt && out.size() >= 2 * pivots_chosen_at_) out.choose_pivots();
  return out;
}

ModelPages ModelPages::without(const std::string& id) const {
  const std::optional<std::size_t> position = position_of(id);
  if (!position) return *this;
  const std::size_t p = page_for(id);
  const SnapshotPage& before = *pages_[p];
  const std::size_t slot = *position - starts_[p];
  ModelPages out;
  out.pages_.reserve(pages_.size());
  out.pages_.insert(out.pages_.end(), pages_.begin(), pages_.begin() + std::ptrdiff_t(p));
  if (before.ids.size() > 1) {  // an emptied page is dropped
    auto page = page_of(before, 0, before.ids.size());
    const auto where = [&](auto& v) { return v.begin() + std::ptrdiff_t(slot); };
    page->ids.erase(where(page->ids));
    page->labels.erase(where(page->labels));
    page->charts.erase(where(page->charts));
    page->payloads.erase(where(page->payloads));
    out.pages_.push_back(published(std::move(page), pivots_));
  }
  out.pages_.insert(out.pages_.end(), pages_.begin() + std::ptrdiff_t(p + 1), pages_.end());
  out.restart();
  out.pivots_ = pivots_;
  out.pivots_chosen_at_ = pivots_chosen_at_;
  return out;
}

}  // namespace reebdex
