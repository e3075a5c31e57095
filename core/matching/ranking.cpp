#include "core/matching/ranking.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <thread>

#include "core/base/parallel_for.h"
#include "core/matching/block_bound_yield.h"
#include "core/matching/bound_order.h"
#include "core/matching/distance_bound.h"
#include "core/matching/summary_bound.h"

namespace reebdex {
namespace {

constexpr std::size_t kModelsPerThread = 512;  // below this, one thread is faster

int thread_count(int requested, std::size_t models) {
  return int(
      std::clamp<std::size_t>(models / kModelsPerThread, 1, std::size_t(worker_count(requested))));
}

// Runs work(begin, end) over [0, n) split into `threads` contiguous blocks.
template <class Work>
void in_parallel(std::size_t n, int threads, const Work& work) {
  if (threads <= 1) {
    work(std::size_t(0), n);
    return;
  }
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] { work(n * t / threads, n * (t + 1) / threads); });
  for (std::thread& thread : pool) thread.join();
}

}  // namespace

std::vector<double> distances_to_all(const ChartSet& query, const ChartSetPages& models,
                                     const ModelDistanceOptions& options, int threads) {
  std::vector<double> out(models.size());
  in_parallel(models.size(), thread_count(threads, models.size()),
              [&](std::size_t begin, std::size_t end) {
                ModelMatcher matcher(options);
                for (std::size_t i = begin; i < end; ++i)
                  out[i] = matcher.distance(query, models[i]);
              });
  return out;
}

namespace {

// The k-th best (distance, index) so far, kept sorted: the answer's order.
using Scored = std::pair<double, int>;

// The ranked answer for `top`, matches included.
std::vector<RankedModel> with_matches(const ChartSet& query, const ChartSetPages& models,
                                      const std::vector<Scored>& top,
                                      const ModelDistanceOptions& options) {
  std::vector<RankedModel> out;
  ModelMatcher matcher(options);
  for (const auto& [distance, index] : top) {
    ModelDistance m = matcher.distance_with_matches(query, models[std::size_t(index)]);
    out.push_back({index, distance, m.rcu, m.spectral, m.rigid, std::move(m.matches)});
  }
  return out;
}

// Candidates refined at a time, per thread: enough to keep the threads busy, few enough that the
// k-th best tightens between batches.
constexpr std::size_t kRefinedPerThread = 32;

}  // namespace

std::vector<RankedModel> rank_models_exhaustive(const ChartSet& query, const ChartSetPages& models,
                                                int k, const ModelDistanceOptions& options,
                                                int threads,
                                                std::span<const std::uint8_t> admitted) {
  const std::vector<double> d = distances_to_all(query, models, options, threads);
  // A distance that is not a finite number ranks nothing (a NaN would break the sort's ordering):
  // a model whose charts give one is left out of the answer, which only ever holds numbers.
  std::vector<Scored> scored;
  scored.reserve(models.size());
  for (std::size_t i = 0; i < models.size(); ++i)
    if (std::isfinite(d[i]) && (admitted.empty() || admitted[i])) scored.push_back({d[i], int(i)});
  const std::size_t top = std::min<std::size_t>(std::max(k, 0), scored.size());
  std::partial_sort(scored.begin(), scored.begin() + std::ptrdiff_t(top), scored.end());
  scored.resize(top);
  return with_matches(query, models, scored, options);
}

namespace {

// The refinement reads models scattered over memory, each in several allocations: asking for the
// next ones early hides most of the waits (a fifth of a refinement's time was spent in them).
void prefetch_set(const ChartSet& set) {
  for (const void* p :
       {static_cast<const void*>(set.disks.data()), static_cast<const void*>(set.annuli.data()),
        static_cast<const void*>(set.log_spectrum.data()),
        static_cast<const void*>(set.rigid.data())})
    __builtin_prefetch(p);
}

// A run of models whose first-stage bounds are computed together: a page with its summary, or a
// slice of a page without one, summarised for this ranking.
struct SummaryRun {
  std::size_t page, offset, size;
};

constexpr std::size_t kUnsummarisedRun = 256;

std::vector<SummaryRun> summary_runs(const ChartSetPages& models) {
  std::vector<SummaryRun> runs;
  for (std::size_t p = 0; p < models.page_count(); ++p) {
    const ChartSetPage& page = models.page(p);
    const std::size_t step = page.summary ? page.sets.size() : kUnsummarisedRun;
    for (std::size_t at = 0; at < page.sets.size(); at += step)
      runs.push_back({p, at, std::min(step, page.sets.size() - at)});
  }
  return runs;
}

// The first stage: log of a lower bound of every model's distance, from the summaries alone.
std::vector<float> first_stage(const ChartSet& query, const ChartSetPages& models,
                               const ModelDistanceOptions& options, int workers) {
  // One query a set of pivots (the pages of a snapshot share one, but for those published
  // before it was chosen).
  const SummaryQuery summary = summary_query(query, options);
  std::vector<SummaryQuery> by_pivots = {summary};
  for (std::size_t p = 0; p < models.page_count(); ++p) {
    const SummaryColumns* columns = models.page(p).summary;
    const RigidPivots* pivots = columns ? columns->pivots() : nullptr;
    if (pivots && std::none_of(by_pivots.begin(), by_pivots.end(),
                               [&](const SummaryQuery& q) { return q.pivots == pivots; }))
      by_pivots.push_back(with_pivots(summary, query, pivots));
  }
  const auto query_for = [&](const SummaryColumns& columns) -> const SummaryQuery& {
    for (const SummaryQuery& q : by_pivots)
      if (q.pivots == columns.pivots()) return q;
    return summary;
  };
  const std::vector<SummaryRun> runs = summary_runs(models);
  std::vector<float> out(models.size());
  in_parallel(runs.size(), workers, [&](std::size_t begin, std::size_t end) {
    for (std::size_t r = begin; r < end; ++r) {
      const SummaryRun& run = runs[r];
      const ChartSetPage& page = models.page(run.page);
      const std::span<float> bounds(out.data() + models.page_start(run.page) + run.offset,
                                    run.size);
      if (page.summary) {
        summary_log_bounds(query_for(*page.summary), *page.summary, bounds);
      } else {
        summary_log_bounds(summary, SummaryColumns(page.sets.subspan(run.offset, run.size)),
                           bounds);
      }
      for (float& b : bounds)
        if (std::isnan(b)) b = -std::numeric_limits<float>::infinity();  // bounds nothing
    }
  });
  return out;
}

// The k best (distance, index) so far, in the answer's order.
class BestSoFar {
 public:
  explicit BestSoFar(std::size_t top) : top_(top) {}
  void add(double distance, int index) {
    if (std::isfinite(distance)) best_.push_back({distance, index});
  }
  void settle() {
    std::sort(best_.begin(), best_.end());
    if (best_.size() > top_) best_.resize(top_);
  }
  // Whether a model of distance at least `bound` can no longer enter: it would rank after the
  // k-th, even on a tie (ties rank by index).
  bool excludes(double bound, int index) const {
    if (top_ == 0) return true;
    if (best_.size() < top_) return false;
    return bound > best_.back().first ||
           (bound == best_.back().first && index > best_.back().second);
  }
  // The same from a first-stage bound, a logarithm with its margin (no tie can be told apart).
  bool excludes_log(float log_bound) const {
    if (top_ == 0) return true;
    if (best_.size() < top_) return false;
    return log_bound > log_kth();
  }
  // log of the k-th best distance, as the first stage's bounds are compared with it.
  float log_kth() const {
    return best_.size() < top_ ? std::numeric_limits<float>::infinity()
                               : float(std::log(best_.back().first));
  }
  const std::vector<Scored>& best() const { return best_; }
  bool full() const { return best_.size() >= top_; }

 private:
  std::size_t top_;
  std::vector<Scored> best_;
};

// Whether the summary bound lets more than a quarter of the admitted models through the k-th
// best so far.
bool summary_spares_few(const std::vector<float>& first, std::span<const std::uint8_t> admitted,
                        std::size_t admitted_count, float log_kth) {
  std::size_t through = 0;
  for (std::size_t i = 0; i < first.size(); ++i)
    through += (admitted.empty() || admitted[i]) && !(first[i] > log_kth);
  return through > admitted_count / 4;
}

// A model past the first stage: its block bound, and the terms its bound and its distance share.
struct Candidate {
  double bound;
  int position;
  ShapeTerms terms;
  bool operator<(const Candidate& other) const {
    return bound < other.bound || (bound == other.bound && position < other.position);
  }
};

// What the second stage did with a model it was asked to match at once.
enum AtOnce : std::uint8_t { kNotMatched, kMatchedBounded, kMatchedUnbounded };

// Second-stage bounds computed at a time, per thread: a few milliseconds of work.
constexpr std::size_t kBoundedPerThread = 1024;
// Refinements at a time grow from kRefinedPerThread to this (per thread) while the ranking goes
// on: a large cluster of near copies is refined in a few batches, not in thousands of thread
// starts, while the first batches stay small enough that the k-th best tightens early.
constexpr std::size_t kMostRefinedPerThread = 2048;

}  // namespace

std::vector<RankedModel> rank_models(const ChartSet& query, const ChartSetPages& models, int k,
                                     const ModelDistanceOptions& options, int threads,
                                     RankingWork* work, std::span<const std::uint8_t> admitted) {
  // The sub-graph matching has no bound but 0 (DistanceBound): every model would be refined, in
  // batches; the exhaustive scan is the same answer without them.
  if (options.part_matching()) {
    if (work) *work = {models.size(), models.size(), models.size()};
    return rank_models_exhaustive(query, models, k, options, threads, admitted);
  }
  const int workers = thread_count(threads, models.size());
  const std::vector<float> first = first_stage(query, models, options, workers);
  BoundOrder order(first, admitted);
  std::size_t admitted_count = 0;
  for (std::size_t i = 0; i < models.size(); ++i) admitted_count += admitted.empty() || admitted[i];
  BestSoFar best(std::min<std::size_t>(std::max(k, 0), admitted_count));
  // Models past the first stage with their second-stage bounds, waiting for the full assignment;
  // refined in order of that bound, as long as it is below the next first-stage bound.
  // Kept sorted; the ones refined are taken from the front.
  std::vector<Candidate> pending, batch_bounds;
  std::size_t head = 0;
  std::vector<int> batch;
  std::vector<Candidate> refining;
  std::vector<double> exact;
  std::size_t refined = 0, past_summary = 0, at_once_count = 0, unbounded_count = 0;
  BlockBoundYield block_bound_yield;
  std::size_t refine_at_once = kRefinedPerThread * std::size_t(workers);
  std::vector<std::uint8_t> taken(models.size());  // handed to the second stage
  bool order_judged = false;
  std::vector<double> at_once_distances;
  std::vector<std::uint8_t> matched;
  // The block bounds of `positions`, those not excluded merged into `pending`. With
  // `match_at_once` and a k-th best known, a model its bound cannot exclude now is matched at
  // once, while its charts are in cache: for near copies, which no bound short of the match tells
  // apart, a second pass over their memory cost as much as the match itself. Where the block
  // bound spares few of them, most are matched without it (BlockBoundYield).
  const auto second_stage = [&](const std::vector<int>& positions, bool match_at_once) {
    past_summary += positions.size();
    batch_bounds.resize(positions.size());
    matched.assign(positions.size(), kNotMatched);
    at_once_distances.resize(positions.size());
    const bool at_once = match_at_once && best.full();
    in_parallel(positions.size(), std::min<int>(workers, int(positions.size() / 256 + 1)),
                [&](std::size_t begin, std::size_t end) {
                  DistanceBound bound_of(options);
                  ModelMatcher matcher(options);
                  BlockBoundYield::Part yield = block_bound_yield.part();
                  for (std::size_t i = begin; i < end; ++i) {
                    if (i + 2 < end) prefetch_set(models[std::size_t(positions[i + 2])]);
                    const ChartSet& model = models[std::size_t(positions[i])];
                    const ShapeTerms terms = shape_terms(query, model, options);
                    const bool bounded = !at_once || yield.asks(positions[i]);
                    const double b = bounded ? bound_of(query, model, terms)
                                             : -std::numeric_limits<double>::infinity();
                    batch_bounds[i] = {std::isnan(b) ? -std::numeric_limits<double>::infinity() : b,
                                       positions[i], terms};
                    if (!at_once) continue;
                    const bool spared = best.excludes(batch_bounds[i].bound, positions[i]);
                    if (bounded) yield.saw(spared);
                    if (!spared) {
                      at_once_distances[i] = matcher.distance(query, model, terms);
                      matched[i] = bounded ? kMatchedBounded : kMatchedUnbounded;
                    }
                  }
                });
    if (at_once) {
      std::size_t bounded_count = 0, spared_count = 0;
      for (std::size_t i = 0; i < batch_bounds.size(); ++i) {
        if (matched[i] != kNotMatched) {
          best.add(at_once_distances[i], batch_bounds[i].position);
          ++refined;
          ++at_once_count;
        }
        unbounded_count += matched[i] == kMatchedUnbounded;
        bounded_count += matched[i] != kMatchedUnbounded;
        spared_count += matched[i] == kNotMatched;
      }
      best.settle();
      block_bound_yield.record(bounded_count, spared_count);
    }
    std::size_t kept = 0;
    for (std::size_t i = 0; i < batch_bounds.size(); ++i)
      if (matched[i] == kNotMatched &&
          !best.excludes(batch_bounds[i].bound, batch_bounds[i].position))
        batch_bounds[kept++] = batch_bounds[i];
    batch_bounds.resize(kept);
    std::sort(batch_bounds.begin(), batch_bounds.end());
    pending.erase(pending.begin(), pending.begin() + std::ptrdiff_t(head));
    head = 0;
    const std::size_t middle = pending.size();
    pending.insert(pending.end(), batch_bounds.begin(), batch_bounds.end());
    std::inplace_merge(pending.begin(), pending.begin() + std::ptrdiff_t(middle), pending.end());
  };
  const auto bound_in_memory_order = [&] {
    std::vector<int> rest;
    for (std::size_t i = 0; i < models.size(); ++i)
      if ((admitted.empty() || admitted[i]) && !taken[i] && !best.excludes_log(first[i]))
        rest.push_back(int(i));
    order.finish();
    second_stage(rest, false);
  };
  for (;;) {
    const float frontier = order.next_bound();
    const bool order_done =
        frontier == std::numeric_limits<float>::infinity() || best.excludes_log(frontier);
    // The largest bounds are at the back: those the k-th best now excludes go first.
    while (pending.size() > head && best.excludes(pending.back().bound, pending.back().position))
      pending.pop_back();
    if (order_done && pending.size() == head) break;
    // Refine while the pending bounds are the tightest known (and without waiting until there is
    // a k-th best): the optimal multi-step order, which refines no model a tighter bound would
    // spare (but for the models matched at once: those matched with their block bound are judged
    // against the k-th best of the start of their batch, those BlockBoundYield matches without it
    // against nothing).
    if (pending.size() > head &&
        (order_done || !best.full() || pending[head].bound <= std::exp(double(frontier)))) {
      // Refine the smallest second-stage bounds.
      const std::size_t take = std::min(pending.size() - head, refine_at_once);
      refine_at_once = std::min(2 * refine_at_once, kMostRefinedPerThread * std::size_t(workers));
      refining.assign(pending.begin() + std::ptrdiff_t(head),
                      pending.begin() + std::ptrdiff_t(head + take));
      head += take;
      // In collection order: the models were loaded, and allocated, in that order, so the reads
      // run forwards through memory.
      std::sort(refining.begin(), refining.end(),
                [](const Candidate& a, const Candidate& b) { return a.position < b.position; });
      exact.assign(refining.size(), 0);
      in_parallel(refining.size(), std::min<int>(workers, int(refining.size())),
                  [&](std::size_t begin, std::size_t end) {
                    ModelMatcher matcher(options);
                    for (std::size_t i = begin; i < end; ++i) {
                      if (i + 2 < end) prefetch_set(models[std::size_t(refining[i + 2].position)]);
                      const Candidate& c = refining[i];
                      exact[i] = matcher.distance(query, models[std::size_t(c.position)], c.terms);
                    }
                  });
      refined += refining.size();
      for (std::size_t i = 0; i < refining.size(); ++i) best.add(exact[i], refining[i].position);
      best.settle();
      // Asked once, at the first k-th best (each asking reads every bound).
      if (!order_judged && best.full()) {
        order_judged = true;
        // The summary cannot exclude most models: bound every one it lets through in collection
        // order, which reads memory forwards, rather than in its order, which jumps.
        if (summary_spares_few(first, admitted, admitted_count, best.log_kth()))
          bound_in_memory_order();
      }
      continue;
    }
    // Bound the next models of the first stage's order with the second stage.
    batch.clear();
    while (batch.size() < kBoundedPerThread * std::size_t(workers)) {
      const float b = order.next_bound();
      if (b == std::numeric_limits<float>::infinity() || best.excludes_log(b)) break;
      const int position = order.take();
      taken[std::size_t(position)] = 1;
      batch.push_back(position);
    }
    // In collection order, which reads memory forwards: the order within a batch changes nothing.
    std::sort(batch.begin(), batch.end());
    second_stage(batch, true);
  }
  if (work) *work = {admitted_count, refined, past_summary, at_once_count, unbounded_count};
  return with_matches(query, models, best.best(), options);
}

}  // namespace reebdex
