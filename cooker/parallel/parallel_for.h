// The cooker's one parallel loop. Every stage that spreads work over cores goes through it,
// so that "the output does not depend on the thread count" is argued once, here.
//
// What it guarantees:
//  - Fixed chunks. [0, n) is cut into chunks [k·chunk, min(n, (k+1)·chunk)), k = 0, 1, …; the
//    cut depends on n and chunk only, never on the thread count or on timing. Every index lies
//    in exactly one chunk and every chunk runs exactly once (unless a chunk throws, below).
//  - Ordered merge. mapChunks returns each chunk's result at the chunk's index, and
//    orderedReduce folds them in chunk order on the calling thread, so a floating-point sum or
//    a concatenated list comes out the same for 1 thread or 64.
//  - Threads. 0 = all cores, resolved by resolveThreads() and nowhere else; never more
//    workers than chunks; one worker runs on the calling thread.
//  - Progress. progress(done, n) is called once per finished chunk, one call at a time (a
//    lock serialises them, whichever worker finished), with `done` (the items of the finished
//    chunks) increasing and the last call's done == n.
//  - Exceptions. An exception thrown by a chunk stops the handing out of chunks; once every
//    worker has returned, it is rethrown on the calling thread (the one of the lowest chunk
//    index if several threw). No std::terminate.
//  - Scratch. parallelForScratch calls makeScratch() once per worker, on the calling thread,
//    before any chunk runs; worker w's chunks get scratch w, one chunk at a time, so no two
//    concurrent chunks ever share one. Stages keep their buffers there instead of in
//    thread_local storage, and the buffers die with the loop.
// Workers are started per call and joined before it returns (no pool outlives a loop), so
// a loop may run inside another one's chunk.
#pragma once

#include <cstddef>
#include <functional>
#include <type_traits>
#include <utility>
#include <vector>

namespace glim::cook {

// Items done (in finished chunks) and the total, serialised; may be empty.
using ParallelProgress = std::function<void(size_t done, size_t total)>;

// The worker count for a thread option: option > 0 as given, 0 (or less) = all cores.
int resolveThreads(int option);

// How many chunks of `chunk` items (0 is taken as 1) cover n items.
size_t chunkCount(size_t n, size_t chunk);

// How many workers a loop over n items in chunks of `chunk` runs on for a thread option:
// min(resolveThreads(threads), chunkCount(n, chunk)), at least 1.
unsigned workerCount(size_t n, size_t chunk, int threads);

namespace detail {
// Runs body(worker, chunkIndex, begin, end) for every chunk on `workers` workers (the calling
// thread is worker 0). The guarantees above are this function's.
void runChunks(size_t n, size_t chunk, unsigned workers,
               const std::function<void(unsigned worker, size_t chunk, size_t begin, size_t end)>& body,
               const ParallelProgress& progress);
}  // namespace detail

// fn(begin, end) for every chunk of [0, n).
template <class Fn>
void parallelFor(size_t n, size_t chunk, int threads, const Fn& fn, const ParallelProgress& progress = {}) {
  detail::runChunks(n, chunk, workerCount(n, chunk, threads),
                    [&](unsigned, size_t, size_t begin, size_t end) { fn(begin, end); }, progress);
}

// fn(scratch, begin, end) for every chunk of [0, n), scratch being the running worker's
// own object made by makeScratch() (see "Scratch" above).
template <class MakeScratch, class Fn>
void parallelForScratch(size_t n, size_t chunk, int threads, const MakeScratch& makeScratch, const Fn& fn,
                        const ParallelProgress& progress = {}) {
  using Scratch = std::decay_t<decltype(makeScratch())>;
  const unsigned workers = workerCount(n, chunk, threads);
  std::vector<Scratch> scratch;
  scratch.reserve(workers);
  for (unsigned w = 0; w < workers; ++w) scratch.push_back(makeScratch());
  detail::runChunks(n, chunk, workers,
                    [&](unsigned worker, size_t, size_t begin, size_t end) { fn(scratch[worker], begin, end); },
                    progress);
}

// Result k = fn(begin, end) of chunk k; chunkCount(n, chunk) results in chunk order.
template <class Fn>
auto mapChunks(size_t n, size_t chunk, int threads, const Fn& fn, const ParallelProgress& progress = {}) {
  using T = std::decay_t<decltype(fn(size_t{}, size_t{}))>;
  std::vector<T> parts(chunkCount(n, chunk));
  detail::runChunks(n, chunk, workerCount(n, chunk, threads),
                    [&](unsigned, size_t k, size_t begin, size_t end) { parts[k] = fn(begin, end); }, progress);
  return parts;
}

// combine(…combine(combine(init, part0), part1)…, partLast) with part k = fn(begin, end) of
// chunk k: the chunks run in parallel, the fold runs in chunk order on the calling thread.
template <class T, class Fn, class Combine>
T orderedReduce(size_t n, size_t chunk, int threads, T init, const Fn& fn, const Combine& combine,
                const ParallelProgress& progress = {}) {
  auto parts = mapChunks(n, chunk, threads, fn, progress);
  for (auto& part : parts) init = combine(std::move(init), std::move(part));
  return init;
}

}  // namespace glim::cook
