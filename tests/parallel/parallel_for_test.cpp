// The cooker's parallel loop (cooker/parallel/parallel_for.h): every index once, the ordered
// merge's sums the same for any thread count, serialised monotone progress, exceptions reaching
// the caller, per-worker scratch never shared by two running chunks.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <memory>
#include <mutex>
#include <numeric>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "cooker/parallel/parallel_for.h"

namespace glim::cook {
namespace {

const int kThreadOptions[] = {0, 1, 2, 7, 64};

TEST(ParallelFor, EveryIndexIsVisitedExactlyOnce) {
  for (size_t n : {size_t(0), size_t(1), size_t(2), size_t(7), size_t(100), size_t(1001), size_t(4097)}) {
    for (size_t chunk : {size_t(1), size_t(3), size_t(64), size_t(5000)}) {
      for (int threads : kThreadOptions) {
        std::vector<std::atomic<int>> visits(n);
        std::atomic<int> badRange{0};
        parallelFor(n, chunk, threads, [&](size_t begin, size_t end) {
          // A chunk is [k·chunk, min(n, (k+1)·chunk)): its start is a multiple of chunk.
          if (begin % chunk != 0 || end > n || end <= begin || (end - begin != chunk && end != n)) ++badRange;
          for (size_t i = begin; i < end; ++i) ++visits[i];
        });
        EXPECT_EQ(badRange.load(), 0) << "n " << n << " chunk " << chunk << " threads " << threads;
        for (size_t i = 0; i < n; ++i)
          ASSERT_EQ(visits[i].load(), 1) << "index " << i << " of n " << n << " chunk " << chunk << " threads " << threads;
      }
    }
  }
}

TEST(ParallelFor, ChunkSizeZeroIsOneAndCountsAreExact) {
  EXPECT_EQ(chunkCount(0, 5), 0u);
  EXPECT_EQ(chunkCount(10, 5), 2u);
  EXPECT_EQ(chunkCount(11, 5), 3u);
  EXPECT_EQ(chunkCount(3, 0), 3u);
  EXPECT_EQ(workerCount(0, 5, 7), 1u);
  EXPECT_EQ(workerCount(11, 5, 7), 3u);  // never more workers than chunks
  EXPECT_EQ(workerCount(100, 1, 7), 7u);
  EXPECT_EQ(resolveThreads(3), 3);
  EXPECT_GE(resolveThreads(0), 1);
  std::vector<int> seen(3, 0);
  parallelFor(3, 0, 2, [&](size_t b, size_t e) {
    EXPECT_EQ(e, b + 1);
    seen[b] += 1;
  });
  EXPECT_EQ(seen, std::vector<int>(3, 1));
}

TEST(ParallelFor, MoreThreadsThanChunksStartsOnlyOneWorkerPerChunk) {
  std::mutex m;
  std::set<std::thread::id> ids;
  parallelFor(10, 4, 64, [&](size_t, size_t) {
    std::lock_guard<std::mutex> g(m);
    ids.insert(std::this_thread::get_id());
  });
  EXPECT_LE(ids.size(), 3u);
}

// Values of wildly different magnitudes: where the sum is cut changes its float result.
std::vector<float> orderSensitiveData(size_t n) {
  std::vector<float> v(n);
  uint32_t s = 12345u;
  for (size_t i = 0; i < n; ++i) {
    s = s * 1664525u + 1013904223u;
    const float mag = float(1u << ((s >> 8) % 24));
    v[i] = ((s >> 4) & 1 ? mag : -mag) * (1.0f + float(s >> 9) / float(1u << 23));
  }
  return v;
}

float sumRange(const std::vector<float>& v, size_t b, size_t e) {
  float s = 0.0f;
  for (size_t i = b; i < e; ++i) s += v[i];
  return s;
}

uint32_t bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

TEST(ParallelFor, OrderedReduceGivesTheSameBitsForAnyThreadCount) {
  const size_t n = 10007, chunk = 97;
  const std::vector<float> v = orderSensitiveData(n);
  // The data is such that a split that follows the thread count would change the sum: one
  // contiguous range per thread (as a naive per-thread partial sum does) gives other bits
  // for 1, 2 and 7 threads, and so does the opposite order.
  auto perThread = [&](size_t threads) {
    float total = 0.0f;
    for (size_t t = 0; t < threads; ++t) total += sumRange(v, n * t / threads, n * (t + 1) / threads);
    return total;
  };
  const std::set<uint32_t> naive = {bits(perThread(1)), bits(perThread(2)), bits(perThread(7))};
  ASSERT_EQ(naive.size(), 3u) << "the test data does not tell summation orders apart";
  float reverse = 0.0f;
  for (size_t i = n; i-- > 0;) reverse += v[i];
  ASSERT_NE(bits(reverse), bits(perThread(1)));

  // The reference: per-chunk sums folded in chunk order, on one thread, by hand.
  float expected = 0.0f;
  for (size_t b = 0; b < n; b += chunk) expected += sumRange(v, b, std::min(n, b + chunk));
  for (int threads : {1, 2, 7, 0, 64}) {
    for (int run = 0; run < 5; ++run) {
      const float got = orderedReduce(
          n, chunk, threads, 0.0f, [&](size_t b, size_t e) { return sumRange(v, b, e); },
          [](float a, float part) { return a + part; });
      ASSERT_EQ(bits(got), bits(expected)) << "threads " << threads << " run " << run;
    }
  }
}

TEST(ParallelFor, MapChunksKeepsChunkOrder) {
  for (int threads : kThreadOptions) {
    const auto parts = mapChunks(1000, 33, threads, [](size_t b, size_t e) {
      std::vector<size_t> ids(e - b);
      std::iota(ids.begin(), ids.end(), b);
      return ids;
    });
    ASSERT_EQ(parts.size(), chunkCount(1000, 33));
    std::vector<size_t> all;
    for (const auto& p : parts) all.insert(all.end(), p.begin(), p.end());
    std::vector<size_t> expected(1000);
    std::iota(expected.begin(), expected.end(), size_t{0});
    EXPECT_EQ(all, expected) << "threads " << threads;
  }
  EXPECT_TRUE(mapChunks(0, 10, 4, [](size_t, size_t) { return 1; }).empty());
}

TEST(ParallelFor, ProgressIsSerialisedMonotoneAndReachesTheTotal) {
  for (size_t n : {size_t(1), size_t(999), size_t(2000)}) {
    for (int threads : kThreadOptions) {
      std::vector<size_t> calls;
      std::atomic<bool> inCallback{false};
      std::atomic<int> overlaps{0}, badTotals{0};
      parallelFor(
          n, 7, threads,
          [&](size_t b, size_t e) {
            volatile size_t sink = 0;
            for (size_t i = b; i < e; ++i) sink = sink + i;
          },
          [&](size_t done, size_t total) {
            if (inCallback.exchange(true)) ++overlaps;
            if (total != n) ++badTotals;
            calls.push_back(done);  // safe only because the calls are serialised
            std::this_thread::yield();
            inCallback = false;
          });
      EXPECT_EQ(overlaps.load(), 0);
      EXPECT_EQ(badTotals.load(), 0);
      ASSERT_EQ(calls.size(), chunkCount(n, 7)) << "one call per chunk";
      for (size_t i = 1; i < calls.size(); ++i) ASSERT_GT(calls[i], calls[i - 1]) << "n " << n << " threads " << threads;
      EXPECT_EQ(calls.back(), n);
    }
  }
}

TEST(ParallelFor, AnExceptionInAWorkerReachesTheCaller) {
  for (int threads : {1, 2, 7}) {
    for (size_t bad : {size_t(0), size_t(13), size_t(99)}) {  // the caller's first chunk, a middle one, the last
      std::atomic<size_t> ran{0};
      try {
        parallelFor(100, 1, threads, [&](size_t b, size_t) {
          ++ran;
          if (b == bad) throw std::runtime_error("chunk " + std::to_string(b) + " failed");
        });
        ADD_FAILURE() << "no exception, threads " << threads << " bad " << bad;
      } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), "chunk " + std::to_string(bad) + " failed");
      }
      EXPECT_LE(ran.load(), 100u);
    }
  }
  // Thrown on a thread other than the caller's (each chunk waits a little, so the other
  // workers do get chunks).
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<int> offCaller{0};
  try {
    parallelFor(64, 1, 4, [&](size_t, size_t) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      if (std::this_thread::get_id() != caller) {
        ++offCaller;
        throw std::logic_error("from a worker thread");
      }
    });
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "from a worker thread");
  }
  EXPECT_GE(offCaller.load(), 1) << "no chunk ran on a worker thread";
  // The lowest failing chunk's exception wins when several throw and all of them run.
  try {
    parallelFor(8, 1, 1, [](size_t b, size_t) {
      if (b >= 3) throw std::runtime_error(std::to_string(b));
    });
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "3");
  }
  // The loop is usable again afterwards.
  std::atomic<int> count{0};
  parallelFor(50, 4, 3, [&](size_t b, size_t e) { count += int(e - b); });
  EXPECT_EQ(count.load(), 50);
}

struct Canary {
  std::atomic<bool>* inUse = nullptr;  // one flag per scratch object, owned by the test
  std::vector<int> buffer;
  size_t chunks = 0;
};

TEST(ParallelFor, WorkerScratchIsNeverSharedByTwoRunningChunks) {
  for (int threads : {1, 2, 7, 0}) {
    std::vector<std::unique_ptr<std::atomic<bool>>> flags;
    std::atomic<int> clashes{0}, made{0};
    std::atomic<size_t> chunksDone{0};
    const size_t n = 3000, chunk = 5;
    std::vector<int> out(n, 0);
    parallelForScratch(
        n, chunk, threads,
        [&] {
          ++made;
          flags.push_back(std::make_unique<std::atomic<bool>>(false));
          Canary c;
          c.inUse = flags.back().get();
          return c;
        },
        [&](Canary& s, size_t b, size_t e) {
          if (s.inUse->exchange(true)) ++clashes;
          s.buffer.assign(e - b, 0);  // scratch contents carried between chunks of one worker
          for (size_t i = b; i < e; ++i) s.buffer[i - b] = int(i) * 3;
          std::this_thread::yield();  // widen the window a shared scratch would show in
          for (size_t i = b; i < e; ++i) out[i] = s.buffer[i - b];
          ++s.chunks;
          chunksDone += 1;
          s.inUse->store(false);
        });
    EXPECT_EQ(clashes.load(), 0) << "threads " << threads;
    EXPECT_EQ(unsigned(made.load()), workerCount(n, chunk, threads));
    EXPECT_EQ(chunksDone.load(), chunkCount(n, chunk));
    for (size_t i = 0; i < n; ++i) ASSERT_EQ(out[i], int(i) * 3);
  }
}

TEST(ParallelFor, LoopsNestInsideAChunk) {
  std::atomic<size_t> total{0};
  parallelFor(6, 1, 3, [&](size_t, size_t) {
    parallelFor(100, 10, 2, [&](size_t b, size_t e) { total += e - b; });
  });
  EXPECT_EQ(total.load(), 600u);
}

}  // namespace
}  // namespace glim::cook
