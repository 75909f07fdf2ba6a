// SPDX-License-Identifier: MIT
#include "numerics/parallel.h"

#include <chrono>

namespace samba {

namespace {

// How long a thread spins for the next loop (or the caller for the others' slices) before it
// sleeps: longer than the serial work between a pass's two loops on the bench cases.
constexpr std::chrono::microseconds kSpin{200};

// Tells the core that this thread waits (a yield to the scheduler cost a fifth of a pass in a
// virtual machine's kernel).
inline void relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Spins on ready() until it holds or kSpin has passed; whether it holds.
template <class Ready>
bool spinUntil(Ready ready) {
  const auto until = std::chrono::steady_clock::now() + kSpin;
  for (int tries = 0;; ++tries) {
    if (ready()) return true;
    if (tries % 64 == 63 && std::chrono::steady_clock::now() > until) return false;
    relax();
  }
}

}  // namespace

WorkerPool::WorkerPool(int threads) : threads_(std::max(1, threadsToUse(threads))) {
  // A WebAssembly build without threads has one (threadsToUse), and no thread is built into it.
#if !defined(__EMSCRIPTEN__) || defined(__EMSCRIPTEN_PTHREADS__)
  for (int worker = 1; worker < threads_; ++worker) workers_.emplace_back(&WorkerPool::work, this, worker);
#endif
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    claim_.fetch_add(std::uint64_t{1} << 32);
  }
  started_.notify_all();
  for (std::thread& worker : workers_) worker.join();
}

void WorkerPool::runChunks(std::uint32_t generation, int worker) {
  std::uint64_t claim = claim_.load();
  while (true) {
    const std::uint64_t loop = loop_.load();
    if (static_cast<std::uint32_t>(claim >> 32) != generation || static_cast<std::uint32_t>(loop >> 32) != generation)
      return;
    const int begin = static_cast<int>(claim & 0xffffffffu), count = static_cast<int>(loop & 0xffffffffu);
    if (begin >= count) return;
    // Fails, with claim reloaded, where another thread claimed first or a new loop began.
    if (!claim_.compare_exchange_weak(claim, claim + static_cast<std::uint64_t>(chunk_.load()))) continue;
    // The chunk is claimed: the loop (its body, count and chunk) stays until it is done.
    run_(body_, begin, std::min(count, begin + chunk_.load()), worker);
    if (unfinished_.fetch_sub(1) == 1 && callerSleeping_.load()) {
      std::lock_guard<std::mutex> lock(mutex_);
      finished_.notify_one();
    }
    claim = claim_.load();
  }
}

void WorkerPool::runOnThreads(int count) {
  // About eight chunks a thread: few enough to claim cheaply, enough to even out.
  const int chunk = std::max(1, count / (8 * threads_));
  chunk_.store(chunk);
  unfinished_.store((count + chunk - 1) / chunk);
  // The new generation, its first index 0: published after the loop's fields.
  const std::uint32_t generation = static_cast<std::uint32_t>(claim_.load() >> 32) + 1;
  loop_.store(static_cast<std::uint64_t>(generation) << 32 | static_cast<std::uint32_t>(count));
  claim_.store(static_cast<std::uint64_t>(generation) << 32);
  // A worker that counted itself asleep before the generation changed is woken; one that counts
  // itself after sees the new generation before it waits (both orders are sequentially consistent).
  if (sleeping_.load() > 0) {
    std::lock_guard<std::mutex> lock(mutex_);
    started_.notify_all();
  }
  runChunks(generation, 0);
  if (spinUntil([&] { return unfinished_.load() == 0; })) return;
  std::unique_lock<std::mutex> lock(mutex_);
  callerSleeping_ = true;
  finished_.wait(lock, [&] { return unfinished_.load() == 0; });
  callerSleeping_ = false;
}

void WorkerPool::work(int worker) {
  std::uint32_t seen = 0;
  auto generation = [&] { return static_cast<std::uint32_t>(claim_.load() >> 32); };
  while (true) {
    if (!spinUntil([&] { return generation() != seen; })) {
      std::unique_lock<std::mutex> lock(mutex_);
      sleeping_.fetch_add(1);
      started_.wait(lock, [&] { return generation() != seen; });
      sleeping_.fetch_sub(1);
    }
    seen = generation();
    if (stop_) return;
    runChunks(seen, worker);
  }
}

}  // namespace samba
