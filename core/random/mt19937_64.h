// MT19937-64 (Matsumoto and Nishimura; Nishimura 2000), the generator behind
// every draw in hublab: the same output sequence as std::mt19937_64 for the
// same seed (tests/random compares them output for output), written so that
// the state refill ("twist") vectorises. libstdc++'s refill picks the matrix
// term with a branch per word and runs word by word; it was about 15% of an
// ATS search. The refill also tempers all 312 outputs at once (vectorised),
// so that a draw is one load rather than a chain of twelve dependent shifts,
// masks and xors in front of whatever waits for it. The standard fixes the
// algorithm, so traces do not change.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace hublab {

class Mt19937_64 {
 public:
  static constexpr std::size_t kWords = 312, kShift = 156;

  explicit Mt19937_64(std::uint64_t seed) {
    x_[0] = seed;
    for (std::size_t i = 1; i < kWords; ++i) x_[i] = 6364136223846793005ULL * (x_[i - 1] ^ (x_[i - 1] >> 62)) + i;
    next_ = kWords;
  }

  std::uint64_t operator()() {
    if (next_ >= kWords) refill();
    return out_[next_++];
  }

 private:
  // Word i becomes x[i + 156] ^ twist(upper bit of x[i], lower 63 of x[i + 1]),
  // indices mod 312; the matrix term is selected by a mask, not a branch.
  static std::uint64_t twist(std::uint64_t upper_word, std::uint64_t lower_word, std::uint64_t far) {
    constexpr std::uint64_t kUpper = ~0ULL << 31, kLower = ~kUpper, kMatrix = 0xB5026F5AA96619E9ULL;
    const std::uint64_t y = (upper_word & kUpper) | (lower_word & kLower);
    return far ^ (y >> 1) ^ ((0 - (y & 1)) & kMatrix);
  }
  // Twists the state and tempers all 312 outputs (mt19937_64.cpp: built for
  // AVX2 too where the compiler can pick at run time; the same words).
  void refill();
  static std::uint64_t temper(std::uint64_t z) {
    z ^= (z >> 29) & 0x5555555555555555ULL;
    z ^= (z << 17) & 0x71D67FFFEDA60000ULL;
    z ^= (z << 37) & 0xFFF7EEE000000000ULL;
    return z ^ (z >> 43);
  }

  std::array<std::uint64_t, kWords> x_{};
  std::array<std::uint64_t, kWords> out_{};  // x_ tempered: the outputs
  std::size_t next_ = kWords;
};

}  // namespace hublab
