#include "core/matching/ranking.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <thread>

#include "core/base/parallel_for.h"
#include "core/matching/distance_bound.h"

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

std::vector<RankedModel> rank_models(const ChartSet& query, const ChartSetPages& models, int k,
                                     const ModelDistanceOptions& options, int threads,
                                     RankingWork* work, std::span<const std::uint8_t> admitted) {
  // The sub-graph matching has no bound but 0 (DistanceBound): every model would be refined, in
  // batches; the exhaustive scan is the same answer without them.
  if (options.part_matching()) {
    if (work) *work = {models.size(), models.size()};
    return rank_models_exhaustive(query, models, k, options, threads, admitted);
  }
  const int workers = thread_count(threads, models.size());
  std::vector<double> bound(models.size());
  in_parallel(models.size(), workers, [&](std::size_t begin, std::size_t end) {
    DistanceBound bound_of(options);
    for (std::size_t i = begin; i < end; ++i) {
      if (!admitted.empty() && !admitted[i]) continue;  // never bounded, never ordered
      const double b = bound_of(query, models[i]);
      bound[i] = std::isnan(b) ? -std::numeric_limits<double>::infinity() : b;  // refine it
    }
  });
  // The models admitted, in collection order; n of them.
  std::vector<int> order;
  order.reserve(models.size());
  for (std::size_t i = 0; i < models.size(); ++i)
    if (admitted.empty() || admitted[i]) order.push_back(int(i));
  const std::size_t n = order.size(), top = std::min<std::size_t>(std::max(k, 0), n);
  const auto before = [&](int a, int b) {
    return bound[std::size_t(a)] < bound[std::size_t(b)] || (bound[a] == bound[b] && a < b);
  };
  // Put in bound order as far as the refinement reaches, not whole: it stops after a few percent
  // of the models, and sorting a million of them took a tenth of a query. order[0, sorted) is
  // sorted and holds the smallest; each extension at least doubles it.
  std::size_t sorted = 0;
  const auto sorted_to = [&](std::size_t at) {
    if (at < sorted) return;
    const std::size_t end = std::min(n, std::max(at + 1, 2 * sorted + 1024));
    std::nth_element(order.begin() + std::ptrdiff_t(sorted),
                     order.begin() + std::ptrdiff_t(end - 1), order.end(), before);
    std::sort(order.begin() + std::ptrdiff_t(sorted), order.begin() + std::ptrdiff_t(end), before);
    sorted = end;
  };
  // Refined in bound order until the next bound is above the k-th best: every model left has a
  // distance at least its bound, so none of them can enter the answer, not even on a tie.
  std::vector<Scored> best;
  std::vector<int> batch;
  std::vector<double> exact;
  std::size_t next = 0, refined = 0;
  const auto beaten = [&](std::size_t at) {
    sorted_to(at);
    return top == 0 || (best.size() == top && bound[std::size_t(order[at])] > best.back().first);
  };
  while (next < n && !beaten(next)) {
    batch.clear();
    while (next < n && batch.size() < kRefinedPerThread * std::size_t(workers) && !beaten(next))
      batch.push_back(order[next++]);
    exact.assign(batch.size(), 0);
    in_parallel(batch.size(), std::min<int>(workers, int(batch.size())),
                [&](std::size_t begin, std::size_t end) {
                  ModelMatcher matcher(options);
                  for (std::size_t i = begin; i < end; ++i)
                    exact[i] = matcher.distance(query, models[std::size_t(batch[i])]);
                });
    refined += batch.size();
    for (std::size_t i = 0; i < batch.size(); ++i)
      if (std::isfinite(exact[i])) best.push_back({exact[i], batch[i]});
    std::sort(best.begin(), best.end());
    if (best.size() > top) best.resize(top);
  }
  if (work) *work = {n, refined};
  return with_matches(query, models, best, options);
}

}  // namespace reebdex
