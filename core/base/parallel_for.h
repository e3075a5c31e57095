// Runs fn(i) for i in [0, n) on `threads` threads (0: the machine's cores), handing out indices
// one at a time so that uneven items (meshes of different sizes) keep every core busy.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace reebdex {

inline int worker_count(int requested) {
  return requested > 0 ? requested : int(std::max(1u, std::thread::hardware_concurrency()));
}

template <class Fn>
void parallel_for(std::size_t n, int threads, const Fn& fn) {
  const int workers =
      int(std::min<std::size_t>(std::size_t(worker_count(threads)), std::max<std::size_t>(n, 1)));
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < n;) fn(i);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < workers; ++t) pool.emplace_back(work);
  work();
  for (std::thread& thread : pool) thread.join();
}

}  // namespace reebdex
