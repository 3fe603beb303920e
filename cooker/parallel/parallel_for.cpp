#include "cooker/parallel/parallel_for.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <limits>
#include <mutex>
#include <system_error>
#include <thread>

namespace glim::cook {

int resolveThreads(int option) {
  if (option > 0) return option;
  return int(std::max(1u, std::thread::hardware_concurrency()));
}

size_t chunkCount(size_t n, size_t chunk) {
  chunk = std::max<size_t>(1, chunk);
  return n / chunk + (n % chunk != 0 ? 1 : 0);
}

unsigned workerCount(size_t n, size_t chunk, int threads) {
  const size_t chunks = std::max<size_t>(1, chunkCount(n, chunk));
  return unsigned(std::min(size_t(resolveThreads(threads)), chunks));
}

namespace detail {

void runChunks(size_t n, size_t chunk, unsigned workers,
               const std::function<void(unsigned, size_t, size_t, size_t)>& body, const ParallelProgress& progress) {
  chunk = std::max<size_t>(1, chunk);
  const size_t chunks = chunkCount(n, chunk);
  if (chunks == 0) return;
  workers = std::max(1u, unsigned(std::min<size_t>(workers, chunks)));

  std::atomic<size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex lock;  // guards done, the progress call and the failure
  size_t done = 0;
  std::exception_ptr failure;
  size_t failedChunk = std::numeric_limits<size_t>::max();
  auto fail = [&](size_t k, std::exception_ptr e) {
    std::lock_guard<std::mutex> g(lock);
    if (k < failedChunk) {
      failedChunk = k;
      failure = std::move(e);
    }
    stop = true;
  };

  auto work = [&](unsigned worker) {
    while (!stop.load(std::memory_order_relaxed)) {
      const size_t k = next.fetch_add(1);
      if (k >= chunks) return;
      const size_t begin = k * chunk, end = std::min(n, begin + chunk);
      try {
        body(worker, k, begin, end);
        if (progress) {
          std::lock_guard<std::mutex> g(lock);
          done += end - begin;
          progress(done, n);
        }
      } catch (...) {
        fail(k, std::current_exception());
        return;
      }
    }
  };

  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  try {
    for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work, w);
  } catch (const std::system_error&) {
    // No more threads to be had: the workers started so far (and this one) do every chunk,
    // and since the chunks do not depend on the worker count, the result is the same.
  }
  work(0);
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace detail

}  // namespace glim::cook
