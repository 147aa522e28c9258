// Memory for the particle beliefs of one search tree (planner/weighted_particles.h):
// a bump allocator that hands out pieces of a few large blocks and frees
// nothing until reset().
//
// Why: a search grows a few thousand small tables by doubling (the weighted
// particle belief of every observation node). Through malloc that was about
// 5% of an ATS search, and keeping each node slot's buffer from search to
// search instead was slower still (7%, measured): the buffers were scattered,
// each sized for the busiest node its slot ever held. From an arena, the
// beliefs of one search lie together in creation order in memory that the
// last search also used, so they stay in cache; an outgrown piece is simply
// abandoned (a belief grown to n by doubling leaves at most n behind).
#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <vector>

namespace hublab::planner {

class SearchArena {
 public:
  SearchArena() = default;
  SearchArena(const SearchArena&) = delete;
  SearchArena& operator=(const SearchArena&) = delete;

  // `bytes` aligned to `align` (at most alignof(std::max_align_t)).
  void* allocate(std::size_t bytes, std::size_t align) {
    std::size_t at = (used_ + align - 1) & ~(align - 1);
    if (blocks_.empty() || at + bytes > capacity_) {
      add_block(bytes);
      at = 0;
    }
    used_ = at + bytes;
    return blocks_.back().get() + at;
  }

  // Every allocation is dead. One block as large as all of them together is
  // kept, so that a search like the last one allocates nothing from the system.
  void reset() {
    if (blocks_.size() > 1) {
      const std::size_t total = total_;
      blocks_.clear();
      total_ = 0;
      add_block(total);
    }
    used_ = 0;
  }

  // The bytes held from the system.
  std::size_t bytes_held() const { return total_; }

  // The first block's size. The arena holds at most this plus twice what was
  // allocated since the last reset (a block that cannot take a request is
  // followed by one as large as all before it).
  static constexpr std::size_t kFirstBlock = 64 * 1024;

 private:
  void add_block(std::size_t at_least) {
    std::size_t size = std::max(kFirstBlock, total_);  // blocks double the arena
    while (size < at_least) size *= 2;
    blocks_.push_back(std::make_unique<std::byte[]>(size));
    capacity_ = size;
    total_ += size;
    used_ = 0;
  }

  std::vector<std::unique_ptr<std::byte[]>> blocks_;
  std::size_t capacity_ = 0;   // of the last block
  std::size_t used_ = 0;       // of the last block
  std::size_t total_ = 0;      // of all blocks
};

}  // namespace hublab::planner
