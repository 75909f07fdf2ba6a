// SPDX-License-Identifier: MIT
// The worker pool of the solver's passes: every index once, for any threads; loops in a row, of
// changing lengths, loops after the threads sleep, and a caller that waits for them.
#include "core/numerics/parallel.h"

#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

using samba::WorkerPool;

namespace {

// How many times forEachChunk visited each index of [0, count), and whether every chunk it handed
// out lay inside the range with a worker of the pool.
struct Visits {
  std::vector<std::atomic<int>> times;
  std::atomic<bool> wellFormed{true};
  explicit Visits(int count) : times(count) {}
};

void visitAll(WorkerPool& pool, int count, Visits& visits) {
  pool.forEachChunk(count, [&](int begin, int end, int worker) {
    if (begin < 0 || end > count || begin >= end || worker < 0 || worker >= pool.threads()) visits.wellFormed = false;
    for (int i = begin; i < end && i < count; ++i) ++visits.times[i];
  });
}

}  // namespace

TEST_CASE("every index is visited once, by a worker of the pool, for any count and threads") {
  for (int threads : {1, 2, 3, 5}) {
    WorkerPool pool(threads);
    CHECK(pool.threads() == threads);
    for (int count : {0, 1, 2, 3, 7, 64, 1000, 12345}) {
      Visits visits(count);
      visitAll(pool, count, visits);
      CHECK(visits.wellFormed);
      int wrong = 0;
      for (const std::atomic<int>& t : visits.times) wrong += t != 1;
      CHECK_MESSAGE(wrong == 0, threads << " threads, " << count << " indices");
    }
  }
}

TEST_CASE("a pool runs thousands of loops in a row, and loops far apart after its threads sleep") {
  WorkerPool pool(2);
  long long sum = 0;
  std::vector<long long> parts(100);
  for (int loop = 0; loop < 5000; ++loop) {
    pool.forEachChunk(100, [&](int begin, int end, int) {
      for (int i = begin; i < end; ++i) parts[i] = static_cast<long long>(loop) * i;
    });
    for (long long part : parts) sum += part;
  }
  // sum over loops of loop * (0 + ... + 99)
  CHECK(sum == 4950LL * (4999LL * 5000 / 2));
  for (int loop = 0; loop < 3; ++loop) {
    // Long enough for the pool's threads to stop spinning and sleep.
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    Visits visits(50);
    visitAll(pool, 50, visits);
    int wrong = 0;
    for (const std::atomic<int>& t : visits.times) wrong += t != 1;
    CHECK(wrong == 0);
  }
}

TEST_CASE("loops of changing lengths in a row: a thread late from one loop claims nothing of the next") {
  // The caller returns once every chunk is done, without waiting for a thread that claimed none, so
  // a thread may still be looking at a loop that has ended when the next begins (a first version of
  // this read the next loop's count with the ended loop's claim, ran a chunk twice and hung).
  for (int threads : {2, 3}) {
    WorkerPool pool(threads);
    int wrong = 0;
    std::atomic<int> outside{0};
    std::vector<int> stamp(100, -1);
    for (int loop = 0; loop < 20000; ++loop) {
      const int count = 1 + loop % 97;
      pool.forEachChunk(count, [&](int begin, int end, int) {
        if (begin < 0 || end > count) ++outside;
        for (int i = begin; i < end && i < count; ++i) stamp[i] = loop;
      });
      for (int i = 0; i < count; ++i) wrong += stamp[i] != loop;
    }
    CHECK_MESSAGE(wrong == 0, threads << " threads");
    CHECK(outside == 0);
  }
}

TEST_CASE("the caller waits for a slow chunk of another thread") {
  WorkerPool pool(2);
  std::vector<int> done(16, 0);
  pool.forEachChunk(16, [&](int begin, int end, int worker) {
    // The caller's chunks are slow enough for the pool's thread to claim some, and those slower,
    // so that the caller, done with its own, stops spinning and sleeps.
    std::this_thread::sleep_for(std::chrono::milliseconds(worker == 0 ? 1 : 5));
    for (int i = begin; i < end; ++i) done[i] = 1;
  });
  int missing = 0;
  for (int d : done) missing += d == 0;
  CHECK(missing == 0);
}
