// How core hands independent pieces of work to a front end that has threads
// (core itself has none: it builds for WebAssembly). A ParallelFor(count,
// body) must call body(i) exactly once for every i < count, in any order and
// possibly at once, and return when all are done; empty, the caller runs them
// in order itself (run_pieces). Results never depend on it: the work is cut
// into pieces by the problem's size alone and the pieces' results combined in
// piece order, so a traced run on all cores and the same run in wasm give the
// same numbers bit for bit. native/runner/thread_parallel_for.h has the threads.
#pragma once

#include <cstddef>
#include <functional>

namespace hublab {

using ParallelFor = std::function<void(std::size_t count, const std::function<void(std::size_t)>& body)>;

// body(0), ..., body(count - 1) through `parallel`, or in order when it is empty.
inline void run_pieces(const ParallelFor& parallel, std::size_t count, const std::function<void(std::size_t)>& body) {
  if (parallel && count > 1) {
    parallel(count, body);
    return;
  }
  for (std::size_t i = 0; i < count; ++i) body(i);
}

}  // namespace hublab
