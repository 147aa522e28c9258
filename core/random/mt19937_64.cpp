#include "random/mt19937_64.h"

namespace hublab {

// The refill is all 64-bit shifts, masks and xors over arrays: SSE2 (every
// x86-64) does two words at a time, AVX2 four. GCC on x86-64 Linux builds it
// both ways and picks by the processor at load time (an ifunc); the outputs
// are the same integers either way. Elsewhere (wasm, other compilers) one
// build.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define HUBLAB_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define HUBLAB_VECTOR_CLONES
#endif

HUBLAB_VECTOR_CLONES void Mt19937_64::refill() {
  // Three loops, so that none reads a word it writes in the same pass:
  // words 0..155 read the old 156..311; 156..310 read the new 0..154.
  for (std::size_t i = 0; i < kWords - kShift; ++i) x_[i] = twist(x_[i], x_[i + 1], x_[i + kShift]);
  for (std::size_t i = kWords - kShift; i < kWords - 1; ++i) x_[i] = twist(x_[i], x_[i + 1], x_[i - (kWords - kShift)]);
  x_[kWords - 1] = twist(x_[kWords - 1], x_[0], x_[kShift - 1]);
  for (std::size_t i = 0; i < kWords; ++i) out_[i] = temper(x_[i]);
  next_ = 0;
}

}  // namespace hublab
