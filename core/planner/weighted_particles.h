// The weighted particle belief of one POMCPOW observation node: the states
// generated into it, each with its step's reward and a running sum of the
// weights Z(o | s, a, s'), drawn from by weight.
//
// It lives in a SearchArena, particles and running sum in one piece that is
// replaced by one twice as large when full (the old piece is abandoned to
// the arena), behind a handle of two pointers and two counts. A search grows
// a few thousand of these from one particle, most of them to a handful: as
// two std::vectors that was two capacity checks per particle and a general
// reallocation path per growth of each, about 8% of an ATS search's
// instructions; as one piece, 3% fewer instructions in all.
//
// The handle does not own its particles: its planner destroys them (destroy())
// before their arena is reset, and copies them into another arena with
// copy_into(). Destroying does nothing for states without a destructor (the
// HUB's particle ids, Tiger's ints); a state that holds memory is destroyed
// as a std::vector would.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <type_traits>

#include "planner/search_arena.h"
#include "random/cumulative_draw.h"
#include "random/rng.h"

namespace hublab::planner {

template <class State>
class WeightedParticles {
 public:
  struct Particle {
    State state;
    double reward;
  };

  // Adds a particle of weight w (memory from `arena`, which must be the one
  // every earlier particle came from).
  void push(SearchArena& arena, const State& s, double reward, double w) {
    if (size_ == capacity_) grow(arena, capacity_ == 0 ? 1 : 2 * capacity_);
    std::construct_at(particles_ + size_, Particle{s, reward});
    cdf_[size_] = (size_ == 0 ? 0.0 : cdf_[size_ - 1]) + w;
    ++size_;
  }

  // A particle's index drawn by weight (draw_cumulative: one uniform draw). Needs size() >= 1.
  std::size_t sample(Rng& rng) const { return draw_cumulative(cdf_, size_, rng); }

  const Particle& operator[](std::size_t i) const { return particles_[i]; }
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return capacity_; }
  double total_weight() const { return size_ == 0 ? 0.0 : cdf_[size_ - 1]; }

  // The same particles in memory from `arena`, exactly as large as they need.
  WeightedParticles copy_into(SearchArena& arena) const {
    WeightedParticles copy;
    if (size_ == 0) return copy;
    copy.grow(arena, size_);
    std::uninitialized_copy_n(particles_, size_, copy.particles_);
    std::copy_n(cdf_, size_, copy.cdf_);
    copy.size_ = size_;
    return copy;
  }

  // Ends the particles' lives and empties the handle (the memory stays with the arena).
  void destroy() {
    std::destroy_n(particles_, size_);
    *this = WeightedParticles{};
  }

  // The arena bytes a piece for n particles takes.
  static constexpr std::size_t bytes_per_particle = sizeof(Particle) + sizeof(double);

 private:
  // Moves the particles into a piece for n of them (n > size_).
  void grow(SearchArena& arena, std::uint32_t n) {
    static_assert(alignof(Particle) >= alignof(double) && sizeof(Particle) % alignof(double) == 0,
                  "the running sum follows the particles in one piece");
    auto* p = static_cast<Particle*>(arena.allocate(n * bytes_per_particle, alignof(Particle)));
    auto* c = reinterpret_cast<double*>(p + n);
    if constexpr (std::is_nothrow_move_constructible_v<Particle>) {
      std::uninitialized_move_n(particles_, size_, p);
    } else {
      std::uninitialized_copy_n(particles_, size_, p);  // if a copy throws, the old piece is intact
    }
    std::destroy_n(particles_, size_);
    std::copy_n(cdf_, size_, c);
    particles_ = p;
    cdf_ = c;
    capacity_ = n;
  }

  Particle* particles_ = nullptr;  // a drawn particle's state and reward share a cache line
  double* cdf_ = nullptr;          // running sum of the weights, after the particles: the draw searches it
  std::uint32_t size_ = 0, capacity_ = 0;
};

}  // namespace hublab::planner
