// The search tree's bump allocator: aligned, disjoint pieces, and a reset
// that reuses its memory.
#include "planner/search_arena.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

using namespace hublab::planner;

TEST_CASE("search arena: pieces are aligned and disjoint, and blocks double") {
  SearchArena arena;
  std::vector<std::pair<std::uintptr_t, std::size_t>> pieces;
  for (std::size_t i = 1; i <= 400; ++i) {
    const std::size_t bytes = (i * 37) % 3000 + 1, align = std::size_t{1} << (i % 4);  // 1, 2, 4, 8
    const auto at = reinterpret_cast<std::uintptr_t>(arena.allocate(bytes, align));
    REQUIRE(at % align == 0);
    pieces.emplace_back(at, bytes);
  }
  std::sort(pieces.begin(), pieces.end());
  for (std::size_t i = 1; i < pieces.size(); ++i) REQUIRE(pieces[i - 1].first + pieces[i - 1].second <= pieces[i].first);
  const std::size_t asked = std::accumulate(pieces.begin(), pieces.end(), std::size_t{0}, [](std::size_t s, const auto& p) { return s + p.second; });
  // Held: at most the first block plus twice what was asked (see kFirstBlock).
  REQUIRE(arena.bytes_held() >= asked);
  REQUIRE(arena.bytes_held() <= SearchArena::kFirstBlock + 2 * asked);
}

TEST_CASE("search arena: after a reset, a search like the last allocates nothing new") {
  SearchArena arena;
  for (int i = 0; i < 100; ++i) arena.allocate(5000, 8);
  const std::size_t held = arena.bytes_held();
  arena.reset();
  REQUIRE(arena.bytes_held() == held);  // one block as large as all before
  const auto* first = static_cast<const std::byte*>(arena.allocate(5000, 8));
  for (int i = 1; i < 100; ++i) arena.allocate(5000, 8);
  REQUIRE(arena.bytes_held() == held);
  arena.reset();
  REQUIRE(static_cast<const std::byte*>(arena.allocate(8, 8)) == first);  // from the start again
}
