#include "parallel.h"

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
    generation_.fetch_add(1);
  }
  started_.notify_all();
  for (std::thread& worker : workers_) worker.join();
}

void WorkerPool::runChunks(int worker) {
  while (true) {
    const int begin = next_.fetch_add(chunk_);
    if (begin >= count_) return;
    run_(body_, begin, std::min(count_, begin + chunk_), worker);
  }
}

void WorkerPool::runOnThreads() {
  // About eight chunks a thread: few enough to claim cheaply, enough to even out.
  chunk_ = std::max(1, count_ / (8 * threads_));
  next_.store(0);
  pending_.store(threads_ - 1);
  generation_.fetch_add(1);
  // A worker that counted itself asleep before the generation changed is woken; one that counts
  // itself after sees the new generation before it waits (both orders are sequentially consistent).
  if (sleeping_.load() > 0) {
    std::lock_guard<std::mutex> lock(mutex_);
    started_.notify_all();
  }
  runChunks(0);
  if (spinUntil([&] { return pending_.load() == 0; })) return;
  std::unique_lock<std::mutex> lock(mutex_);
  callerSleeping_ = true;
  finished_.wait(lock, [&] { return pending_.load() == 0; });
  callerSleeping_ = false;
}

void WorkerPool::work(int worker) {
  unsigned seen = 0;
  while (true) {
    if (!spinUntil([&] { return generation_.load() != seen; })) {
      std::unique_lock<std::mutex> lock(mutex_);
      sleeping_.fetch_add(1);
      started_.wait(lock, [&] { return generation_.load() != seen; });
      sleeping_.fetch_sub(1);
    }
    seen = generation_.load();
    if (stop_) return;
    runChunks(worker);
    // Every worker answers, with chunks done or none: the caller writes the next loop only after.
    if (pending_.fetch_sub(1) == 1 && callerSleeping_.load()) {
      std::lock_guard<std::mutex> lock(mutex_);
      finished_.notify_one();
    }
  }
}

}  // namespace samba
