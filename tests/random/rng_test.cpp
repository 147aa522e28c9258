#include "random/rng.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "random/mt19937_64.h"

using hublab::Rng;

TEST_CASE("raw output is std::mt19937_64's - identical on every platform") {
  Rng rng(5489);  // the standard's default seed
  for (int i = 1; i < 10000; ++i) rng.next();
  // The C++ standard fixes the 10000th output of a default-seeded mt19937_64.
  CHECK(rng.next() == 9981545732273789042ULL);
}

TEST_CASE("hublab's MT19937-64 gives std::mt19937_64's outputs, seed for seed, across many refills") {
  for (std::uint64_t seed : {0ULL, 1ULL, 5489ULL, 0x9e3779b97f4a7c15ULL, ~0ULL}) {
    std::mt19937_64 standard(seed);
    hublab::Mt19937_64 ours(seed);
    INFO("seed " << seed);
    for (int i = 0; i < 5000; ++i) REQUIRE(ours() == standard());  // 16 refills of 312 words
  }
}

TEST_CASE("uniform() lies in the unit interval from 0 up to 1 and is the top 53 bits of one output") {
  Rng a(7), b(7);
  for (int i = 0; i < 1000; ++i) {
    const double u = a.uniform();
    CHECK(u >= 0.0);
    CHECK(u < 1.0);
    CHECK(u == static_cast<double>(b.next() >> 11) / 9007199254740992.0);
  }
}

TEST_CASE("below(n) is uniform: counts within 5 standard errors") {
  Rng rng(11);
  for (std::uint64_t n : {1ULL, 2ULL, 3ULL, 7ULL, 10ULL}) {
    const int draws = 70000;
    std::vector<int> counts(n, 0);
    for (int i = 0; i < draws; ++i) {
      const auto x = rng.below(n);
      REQUIRE(x < n);
      ++counts[x];
    }
    const double p = 1.0 / static_cast<double>(n);
    const double se = std::sqrt(draws * p * (1 - p));
    for (int c : counts) CHECK(std::abs(c - draws * p) <= 5 * se + 1e-9);
  }
  CHECK_THROWS(rng.below(0));
}

TEST_CASE("categorical draws follow the weights and skip zero weights") {
  Rng rng(3);
  const std::vector<double> w = {0.0, 1.0, 0.0, 3.0, 0.0};
  const int draws = 40000;
  int threes = 0;
  for (int i = 0; i < draws; ++i) {
    const auto k = rng.categorical(w);
    REQUIRE((k == 1 || k == 3));
    threes += k == 3;
  }
  const double se = std::sqrt(draws * 0.75 * 0.25);
  CHECK(std::abs(threes - 0.75 * draws) <= 5 * se);
  CHECK_THROWS(rng.categorical(std::vector<double>{0.0, 0.0}));
}

TEST_CASE("derived seeds depend on every path element and on order") {
  using hublab::derive_seed;
  CHECK(derive_seed(1, {2, 3}) == derive_seed(1, {2, 3}));
  CHECK(derive_seed(1, {2, 3}) != derive_seed(1, {3, 2}));
  CHECK(derive_seed(1, {2, 3}) != derive_seed(2, {2, 3}));
  CHECK(derive_seed(1, {2}) != derive_seed(1, {2, 0}));
}
