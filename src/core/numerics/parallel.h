// SPDX-License-Identifier: MIT
// parallel.h: runs a loop's body over its range on several threads, kept for the passes of one solve.
//
// WorkerPool pool(t) starts t - 1 threads (none for t <= 1, and none in a WebAssembly build without
// threads); pool.forEachChunk(count, body) calls body(begin, end, worker) on chunks [begin, end) of
// [0, count) that the calling thread (worker 0) and the pool's (1..t-1) claim in turn until none is
// left (a thread done early takes more: frames and dancers cost unequally), and returns once all are
// done, without waiting for a thread that claimed none (on a busy machine a thread may wait for a
// core for milliseconds, a pass's time several times over); with one thread, body(0, count, 0).
// The callers make every index's work independent of the others and of which worker does it, and
// write it to its own place (a worker's scratch is only scratch), so the result is the same bits
// for any number of threads. The threads wait for the
// next loop spinning for a while before they sleep: a solve's passes call two loops a few hundred
// microseconds apart, and waking a sleeping thread costs tens of microseconds.
// threadsToUse(0) is the machine's cores (in WebAssembly at most kMostWebThreads);
// threadsFor(asked, samples) is the threads of a solve over that many samples (dancers x frames):
// `asked` when given, else one below kThreadedSamples (a pass then takes less than handing a chunk
// to another thread costs), else the machine's cores.
#pragma once

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace samba {

#if defined(__EMSCRIPTEN_PTHREADS__)
// A WebAssembly build with threads starts its pool of threads with the module, one fewer than the
// cores and at most kMostWebThreads - 1 (src/wasm/CMakeLists.txt sets both, PTHREAD_POOL_SIZE): a
// thread started later would begin only once the solve had returned to the browser's event loop, so
// a solve uses no more. Measured on two cores only (docs/history.md).
constexpr int kMostWebThreads = SAMBA_MOST_WEB_THREADS;
#endif

inline int threadsToUse(int asked) {
#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
  (void)asked;
  return 1;
#elif defined(__EMSCRIPTEN_PTHREADS__)
  const int most = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, kMostWebThreads);
  return asked > 0 ? std::min(asked, most) : most;
#else
  if (asked > 0) return asked;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
#endif
}

// Measured in docs/history.md ("Threads for small dances").
constexpr double kThreadedSamples = 400;

inline int threadsFor(int asked, double samples) {
  if (asked > 0) return threadsToUse(asked);
  return samples < kThreadedSamples ? 1 : threadsToUse(0);
}

class WorkerPool {
 public:
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return threads_; }

  template <class Body>
  void forEachChunk(int count, const Body& body) {
    if (threads_ == 1 || count <= 1) {
      if (count > 0) body(0, count, 0);
      return;
    }
    body_ = &body;
    run_ = [](const void* b, int begin, int end, int worker) { (*static_cast<const Body*>(b))(begin, end, worker); };
    runOnThreads(count);
  }

 private:
  // Claims and runs chunks of the loop of the given generation until none is left.
  void runChunks(std::uint32_t generation, int worker);
  void runOnThreads(int count);
  void work(int worker);

  int threads_ = 1;
  // The loop's generation (high 32 bits) and its first index not yet claimed (low 32 bits): a
  // thread claims a chunk of the loop it saw begin only, so one that wakes late claims nothing of
  // the next.
  std::atomic<std::uint64_t> claim_{0};
  // The loop's generation (high 32 bits) and count (low): a thread that saw the generation end
  // reads the next loop's count only with its generation, and so claims nothing with it.
  std::atomic<std::uint64_t> loop_{0};
  std::atomic<int> chunk_{1};
  std::atomic<int> unfinished_{0};  // chunks of the loop not yet done
  const void* body_ = nullptr;
  void (*run_)(const void*, int, int, int) = nullptr;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable started_, finished_;
  std::atomic<int> sleeping_{0};  // workers asleep on started_
  std::atomic<bool> callerSleeping_{false}, stop_{false};
};

}  // namespace samba
