#pragma once
// A minimal thread pool for the benchmarks: indices 0..jobs-1 handed out to
// `threads` workers in order; the first exception is rethrown after all join.
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace kt::bench {

/// Runs `jobs` indices on `threads` workers; rethrows the first failure.
template <class F>
void parallel_for(std::size_t jobs, unsigned threads, F&& work) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    for (std::size_t i = next++; i < jobs; i = next++) {
      try {
        work(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace kt::bench
