// Theorems 3.2 and 3.3 as printed against the exact negative binomial
// quantile they bound (the printed bounds fail; the corrected ones hold), and
// the simulation against the exact quantile.
#include "estimation/query_bounds.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "scenario/presets.h"

using namespace hublab;

TEST_CASE("the worst accuracy is the sigmoid of beta times the smallest positive gap") {
  const Scenario sc = load_preset("paper-recommendation");  // levels -2, 3, 8: gap 5; betas 0, 0.01, 50
  CHECK(worst_accuracy(sc, 0) == 0.5);
  CHECK(worst_accuracy(sc, 1) == Approx(1.0 / (1.0 + std::exp(-0.05))));
  CHECK(worst_accuracy(sc, 2) == Approx(1.0));
  CHECK_THROWS(worst_accuracy(sc, 3));
}

TEST_CASE("the exact quantile of queries until r correct answers, by hand") {
  CHECK(negative_binomial_quantile(1, 0.5, 0.99) == 7);  // 1 - 2^-7 = 0.992
  CHECK(negative_binomial_quantile(1, 0.5, 0.5) == 1);
  CHECK(negative_binomial_quantile(3, 0.9, 0.95) == 5);  // Pr(T <= 4) = 0.9477, Pr(T <= 5) = 0.9914
  CHECK(negative_binomial_quantile(4, 1.0, 0.9) == 4);
}

TEST_CASE("Theorem 3.2 as printed promises too few queries; the corrected bound holds") {
  // The counterexample: one correct answer at accuracy 1/2 with 99% confidence.
  CHECK(paper_upper_bound(1, 0.5, 0.99) == Approx(1.0101).epsilon(1e-3));
  CHECK(paper_upper_bound(1, 0.5, 0.99) < negative_binomial_quantile(1, 0.5, 0.99));
  for (int r : {1, 3, 10, 50})
    for (double p : {0.51, 0.6, 0.75, 0.9, 0.99})
      for (double kappa : {0.5, 0.9, 0.95, 0.99}) {
        INFO("r " << r << " p " << p << " kappa " << kappa);
        CHECK(markov_upper_bound(r, p, kappa) >= negative_binomial_quantile(r, p, kappa));
      }
}

TEST_CASE("Theorem 3.3 as printed is negative above kappa = p; the corrected bound holds") {
  CHECK(paper_lower_bound(3, 0.9, 0.95) < 0.0);
  CHECK(paper_lower_bound(3, 0.6, 0.99) < 0.0);
  for (int items : {2, 3, 5})
    for (double p : {0.51, 0.75, 0.9})
      for (double kappa : {0.5, 0.9, 0.99}) {
        const int pairs = items * (items - 1) / 2;
        INFO("items " << items << " p " << p << " kappa " << kappa);
        CHECK(markov_lower_bound(pairs, p, kappa) <= negative_binomial_quantile(pairs, p, kappa));
      }
}

TEST_CASE("the simulated quantile agrees with the exact one") {
  Rng rng(9);
  for (const auto& [r, p] : {std::pair{1, 0.5}, std::pair{3, 0.9}, std::pair{6, 0.62}}) {
    const auto exact = negative_binomial_quantile(r, p, 0.95);
    const auto sim = simulated_quantile(r, p, 0.95, 200000, rng);
    INFO("r " << r << " p " << p);
    // 200,000 trials put the empirical 95% quantile within one query of the exact one.
    CHECK(std::llabs(sim - exact) <= 1);
  }
}
