// A node's particle belief in arena memory: its particles and weights
// through growth and copies, draws as draw_cumulative's, and the lives of
// states that own memory (none leaked, none destroyed twice); then a search
// whose states own memory, with tree reuse.
#include "planner/weighted_particles.h"

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "planner/leaf_estimators.h"
#include "planner/pomcpow.h"
#include "planner/tiger_pomdp.h"

using namespace hublab;
using namespace hublab::planner;

namespace {

// A state that counts the live copies of itself and owns heap memory.
struct Counted {
  static inline int live = 0;
  std::string name;
  int value = 0;
  explicit Counted(int v) : name("state " + std::to_string(v) + std::string(40, '.')), value(v) { ++live; }
  Counted(const Counted& o) : name(o.name), value(o.value) { ++live; }
  Counted(Counted&& o) noexcept : name(std::move(o.name)), value(o.value) { ++live; }
  Counted& operator=(const Counted&) = default;
  Counted& operator=(Counted&&) = default;
  ~Counted() { --live; }
};

// The tiger problem with a state that owns memory (a string) and counts itself.
struct CountedTiger {
  using State = Counted;
  using Observation = int;
  Tiger tiger;
  int num_actions() const { return tiger.num_actions(); }
  double discount() const { return tiger.discount(); }
  bool is_terminal(const State& s) const { return tiger.is_terminal(s.value); }
  Transition<State, Observation> generate(const State& s, int a, Rng& rng) const {
    const auto t = tiger.generate(s.value, a, rng);
    return {Counted(t.next), t.observation, t.reward};
  }
  double observation_weight(const State& s, int a, const State& next, const Observation& o) const {
    return tiger.observation_weight(s.value, a, next.value, o);
  }
};

class CountedZeroLeaf : public LeafEstimator<Counted, int> {
 public:
  double estimate(const Counted&, const Leaf<int>&, Rng&) override { return 0.0; }
};

}  // namespace

TEST_CASE("weighted particles: particles and weights survive growth and copies; draws are draw_cumulative's") {
  SearchArena arena, other;
  WeightedParticles<int> b;
  std::vector<double> cdf;
  double total = 0.0;
  for (int i = 0; i < 1000; ++i) {
    const double w = (i % 7) * 0.25;
    b.push(arena, i, -0.5 * i, w);
    cdf.push_back(total += w);
    REQUIRE(b.size() == static_cast<std::size_t>(i + 1));
    REQUIRE(b.capacity() >= b.size());
  }
  REQUIRE(b.capacity() == 1024);  // doubling from one
  REQUIRE(b.total_weight() == total);
  for (int i = 0; i < 1000; ++i) {
    REQUIRE(b[static_cast<std::size_t>(i)].state == i);
    REQUIRE(b[static_cast<std::size_t>(i)].reward == -0.5 * i);
  }
  const WeightedParticles<int> copy = b.copy_into(other);
  REQUIRE(copy.size() == 1000);
  REQUIRE(copy.capacity() == 1000);  // exactly as large as needed
  Rng r1(8), r2(8), r3(8);
  for (int k = 0; k < 500; ++k) {
    const std::size_t expected = draw_cumulative(cdf.data(), cdf.size(), r1);
    REQUIRE(b.sample(r2) == expected);
    REQUIRE(copy.sample(r3) == expected);
  }
  REQUIRE(copy[999].state == 999);
}

TEST_CASE("weighted particles: states that own memory live exactly as long as their belief") {
  Counted::live = 0;
  {
    SearchArena arena, other;
    WeightedParticles<Counted> b;
    for (int i = 0; i < 100; ++i) b.push(arena, Counted(i), 0.0, 1.0);  // grows seven times
    REQUIRE(Counted::live == 100);
    WeightedParticles<Counted> copy = b.copy_into(other);
    REQUIRE(Counted::live == 200);
    REQUIRE(copy[57].state.name == b[57].state.name);
    b.destroy();
    REQUIRE(Counted::live == 100);
    REQUIRE(b.size() == 0);
    REQUIRE(copy[99].state.value == 99);
    copy.destroy();
  }
  REQUIRE(Counted::live == 0);
}

TEST_CASE("a search whose states own memory, with tree reuse, leaves no state alive") {
  Counted::live = 0;
  {
    const CountedTiger model;
    PomcpowOptions o;
    o.tree_queries = 2000;
    o.max_depth = 6;
    o.reuse_tree = true;
    o.seed = 4;
    Pomcpow<CountedTiger> planner(model, o);
    CountedZeroLeaf leaf;
    Rng truth(1);
    for (int step = 0; step < 5; ++step) {
      const int a = planner.plan([](Rng& rng) { return Counted(static_cast<int>(rng.below(2))); }, leaf);
      REQUIRE(a >= 0);
      REQUIRE(Counted::live > 0);  // the tree's particles
      const auto t = model.generate(Counted(0), a, truth);
      planner.advance(a, t.observation);  // keeps a subtree: its particles are copied, the rest destroyed
    }
  }
  REQUIRE(Counted::live == 0);
}
