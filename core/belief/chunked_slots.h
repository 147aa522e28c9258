// Numbered slots of a fixed number of doubles, allocated in chunks of about
// 1 MiB as slots are first used and never moved: a growing std::vector would
// briefly hold its old and new copy (twice the memory at the worst moment) and
// would invalidate pointers into it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <vector>

namespace hublab {

class ChunkedSlots {
 public:
  // Slots of `width` doubles each (at least 1).
  explicit ChunkedSlots(std::size_t width = 1)
      : width_(width < 1 ? 1 : width), per_chunk_(std::max<std::size_t>(1, kChunkDoubles / width_)) {}

  std::size_t width() const { return width_; }
  // Makes slots 0..n-1 usable (their contents are uninitialised until written).
  void ensure(std::size_t n) {
    while (chunks_.size() * per_chunk_ < n) chunks_.emplace_back(new double[per_chunk_ * width_]);
  }
  double* operator[](std::size_t slot) { return chunks_[slot / per_chunk_].get() + slot % per_chunk_ * width_; }
  const double* operator[](std::size_t slot) const { return chunks_[slot / per_chunk_].get() + slot % per_chunk_ * width_; }

  // The bytes `slots` slots of `width` doubles take (whole chunks).
  static double memory_bytes(double width, double slots) {
    width = std::max(width, 1.0);
    const double per_chunk = std::max(1.0, std::floor(static_cast<double>(kChunkDoubles) / width));
    return 8.0 * width * per_chunk * std::ceil(std::max(slots, 0.0) / per_chunk);
  }

 private:
  static constexpr std::size_t kChunkDoubles = std::size_t(1) << 17;  // 1 MiB
  std::size_t width_, per_chunk_;
  std::vector<std::unique_ptr<double[]>> chunks_;
};

}  // namespace hublab
