// The search tree's bump allocator: aligned, disjoint pieces; a reset that
// reuses its memory; vectors over it that grow, move and swap like any vector.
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

TEST_CASE("search arena: vectors over it keep their values through growth, moves and swaps") {
  SearchArena arena;
  using Vec = std::vector<double, ArenaAllocator<double>>;
  Vec a{ArenaAllocator<double>(&arena)}, b{ArenaAllocator<double>(&arena)};
  for (int i = 0; i < 1000; ++i) a.push_back(i * 0.5);
  for (int i = 0; i < 10; ++i) b.push_back(-i);
  std::swap(a, b);
  REQUIRE(b.size() == 1000);
  REQUIRE(a.size() == 10);
  for (int i = 0; i < 1000; ++i) REQUIRE(b[static_cast<std::size_t>(i)] == i * 0.5);
  Vec c = std::move(b);
  REQUIRE(c.size() == 1000);
  REQUIRE(c.back() == 499.5);
  REQUIRE(c.get_allocator() == a.get_allocator());
  SearchArena other;
  REQUIRE_FALSE(Vec(ArenaAllocator<double>(&other)).get_allocator() == a.get_allocator());
}
