#include "runner/thread_parallel_for.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace hublab::cli {

int machine_threads() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

ParallelFor thread_parallel_for(int threads) {
  if (threads <= 1) return {};
  return [threads](std::size_t count, const std::function<void(std::size_t)>& body) {
    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};
    std::exception_ptr error;
    std::mutex error_mutex;
    const auto work = [&] {
      for (std::size_t i; !failed && (i = next++) < count;) {
        try {
          body(i);
        } catch (...) {
          const std::lock_guard<std::mutex> lock(error_mutex);
          if (!error) error = std::current_exception();
          failed = true;
        }
      }
    };
    // Threads are made per call: a call is one row's sweep (milliseconds), their start some tens of microseconds.
    std::vector<std::thread> helpers;
    const std::size_t extra = std::min(static_cast<std::size_t>(threads - 1), count > 0 ? count - 1 : 0);  // the caller is one
    try {
      helpers.reserve(extra);
      for (std::size_t t = 0; t < extra; ++t) helpers.emplace_back(work);
    } catch (...) {  // no thread to be had: the ones started and this one do the pieces
    }
    work();
    for (auto& h : helpers) h.join();
    if (error) std::rethrow_exception(error);
  };
}

}  // namespace hublab::cli
