// parallel.h: runs a loop's body on contiguous slices of its range, one thread per slice.
//
// forEachSlice(count, threads, body) calls body(begin, end, worker) for worker = 0..t-1 on the t
// slices of [0, count) (t = threads, at most count; the last slices one shorter), on t threads when
// t > 1, and waits for all. The callers make every index's work independent of the others and write
// it to its own place, so the result is the same bits for any number of threads. threadsToUse(0) is
// the machine's cores; a WebAssembly build without threads always runs one. threadsFor(asked, samples)
// is the threads of a solve over that many samples (dancers x frames): `asked` when given, else one
// below kThreadedSamples (a pass then takes a few milliseconds, less than starting threads costs on a
// busy machine), else the machine's cores.
#pragma once

#include <algorithm>
#include <thread>
#include <vector>

namespace samba {

inline int threadsToUse(int asked) {
#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
  (void)asked;
  return 1;
#else
  if (asked > 0) return asked;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
#endif
}

constexpr double kThreadedSamples = 10000;

inline int threadsFor(int asked, double samples) {
  if (asked > 0) return threadsToUse(asked);
  return samples < kThreadedSamples ? 1 : threadsToUse(0);
}

template <class Body>
void forEachSlice(int count, int threads, Body body) {
  const int slices = std::max(1, std::min(threads, count));
  auto slice = [&](int worker) {
    const int begin = static_cast<int>(static_cast<long long>(count) * worker / slices);
    const int end = static_cast<int>(static_cast<long long>(count) * (worker + 1) / slices);
    body(begin, end, worker);
  };
  if (slices == 1) {
    slice(0);
    return;
  }
#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
  for (int worker = 0; worker < slices; ++worker) slice(worker);
#else
  std::vector<std::thread> workers;
  for (int worker = 1; worker < slices; ++worker) workers.emplace_back(slice, worker);
  slice(0);
  for (std::thread& worker : workers) worker.join();
#endif
}

}  // namespace samba
