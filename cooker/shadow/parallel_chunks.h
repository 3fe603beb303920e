// Work split for the shadow stages: fixed-size chunks handed out to worker threads.
// Each chunk writes only its own outputs, so results do not depend on the thread count.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace glim::cook {

// Calls fn(begin, end) for consecutive chunks of [0, count), from `threads` workers (0 = all cores).
template <class Fn>
void parallelChunks(size_t count, size_t chunk, int threads, const Fn& fn) {
  if (count == 0) return;
  unsigned n = threads > 0 ? unsigned(threads) : std::max(1u, std::thread::hardware_concurrency());
  n = unsigned(std::min<size_t>(n, (count + chunk - 1) / chunk));
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (;;) {
      size_t begin = next.fetch_add(chunk);
      if (begin >= count) return;
      fn(begin, std::min(count, begin + chunk));
    }
  };
  if (n <= 1) return worker();
  std::vector<std::thread> pool;
  for (unsigned i = 1; i < n; ++i) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
}

}  // namespace glim::cook
