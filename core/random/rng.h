// The one random number generator of hublab, and the seed scheme.
//
// Reproducibility rule: the same seed gives the same trace natively and in
// WebAssembly. MT19937-64 (the standard's std::mt19937_64, here in
// random/mt19937_64.h with a faster refill) produces identical raw output on
// every platform, but the standard distributions (uniform_int_distribution, ...) differ between
// libstdc++ and libc++, so every draw here is computed from raw 64-bit outputs.
// Callers must make at most one draw per statement: C++ leaves the evaluation
// order of function arguments unspecified, and compilers do differ.
#pragma once

#include <cstdint>
#include <span>

#include "random/mt19937_64.h"

namespace hublab {

class Rng {
  // 128-bit products for Lemire's method (a GCC and Clang extension, also in WebAssembly).
  __extension__ typedef unsigned __int128 Wide;

 public:
  explicit Rng(std::uint64_t seed) : gen_(seed) {}

  // The next raw 64-bit output of the generator.
  std::uint64_t next() { return gen_(); }

  // A double uniform on [0, 1), from the top 53 bits of one raw output: every
  // value k * 2^-53 for k < 2^53.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  // An integer uniform on [0, n), n >= 1, exactly unbiased (Lemire's method).
  // Defined here, as uniform() and bernoulli() are, so that planners' inner
  // loops inline them.
  std::uint64_t below(std::uint64_t n) {
    if (n == 0) throw_below_zero();
    // Lemire's multiply-and-shift: the high word of x * n is uniform on [0, n)
    // once the few low words below 2^64 mod n are rejected. Exactly unbiased, and
    // the costly modulo runs only when a low word is smaller than n.
    Wide m = static_cast<Wide>(next()) * n;
    auto low = static_cast<std::uint64_t>(m);
    if (low < n) {
      const std::uint64_t threshold = (0 - n) % n;  // 2^64 mod n
      while (low < threshold) {
        m = static_cast<Wide>(next()) * n;
        low = static_cast<std::uint64_t>(m);
      }
    }
    return static_cast<std::uint64_t>(m >> 64);
  }

  // True with probability p (p outside [0, 1] is clamped).
  bool bernoulli(double p) { return uniform() < p; }

  // An index drawn with probability weights[i] / sum(weights). Weights must be
  // non-negative with a positive sum; one uniform draw.
  std::size_t categorical(std::span<const double> weights);

 private:
  [[noreturn]] static void throw_below_zero();
  Mt19937_64 gen_;
};

// SplitMix64 finaliser: a bijective 64-bit mix with good avalanche.
std::uint64_t mix64(std::uint64_t x);

// The seed of one independent stream, derived from a master seed and a path of
// indices (for example task, run, stream). Equal paths give equal seeds; the
// order of derivation elsewhere in the program never matters.
std::uint64_t derive_seed(std::uint64_t master, std::span<const std::uint64_t> path);
std::uint64_t derive_seed(std::uint64_t master, std::initializer_list<std::uint64_t> path);

}  // namespace hublab
