#include "core/matching/ranking.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include "core/base/parallel_for.h"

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

std::vector<double> distances_to_all(const ChartSet& query, std::span<const ChartSet> models,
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

std::vector<RankedModel> rank_models(const ChartSet& query, std::span<const ChartSet> models, int k,
                                     const ModelDistanceOptions& options, int threads) {
  const std::vector<double> d = distances_to_all(query, models, options, threads);
  // A distance that is not a finite number ranks nothing (a NaN would break the sort's ordering):
  // a model whose charts give one is left out of the answer, which only ever holds numbers.
  std::vector<int> order;
  order.reserve(models.size());
  for (std::size_t i = 0; i < models.size(); ++i)
    if (std::isfinite(d[i])) order.push_back(int(i));
  const std::size_t top = std::min<std::size_t>(std::max(k, 0), order.size());
  auto closer = [&](int a, int b) { return d[a] < d[b] || (d[a] == d[b] && a < b); };
  std::partial_sort(order.begin(), order.begin() + top, order.end(), closer);
  std::vector<RankedModel> out;
  ModelMatcher matcher(options);
  for (std::size_t r = 0; r < top; ++r) {
    ModelDistance m = matcher.distance_with_matches(query, models[order[r]]);
    out.push_back({order[r], d[order[r]], m.rcu, m.spectral, std::move(m.matches)});
  }
  return out;
}

}  // namespace reebdex
