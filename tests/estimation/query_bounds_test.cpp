// Theorems 3.2 and 3.3 as printed against the exact negative binomial
// quantile they bound (the printed bounds fail; the corrected ones hold), and
// the simulation against the exact quantile.
#include "estimation/query_bounds.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "scenario/presets.h"
#include "scenario/scenario_error.h"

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

TEST_CASE("queries until the posterior names the better item: by hand, never for beta 0, one for an exact teacher") {
  // p = 3/4, kappa = 0.95: log(19) / log(3) = 2.68, so a lead of 3 right answers; E[N] = 3 / 0.5 = 6.
  CHECK(identification_lead(0.75, 0.95) == 3);
  CHECK(identification_mean(0.75, 0.95) == Approx(6.0));
  // Pr(N = 3) = p^3 = 0.421875, Pr(N = 5) = (3/5) C(5, 4) p^4 q = 0.2373: the median is 5.
  CHECK(identification_quantile(0.75, 0.95, 0.42) == 3);
  CHECK(identification_quantile(0.75, 0.95, 0.5) == 5);
  CHECK(identification_quantile(0.75, 0.95, 0.9) == 11);  // cdf(9) = 0.8705, cdf(11) = 0.9175
  // A coin-flipping teacher (beta 0) never moves the posterior, whatever the confidence.
  CHECK(identification_lead(0.5, 0.6) == -1);
  CHECK(std::isinf(identification_mean(0.5, 0.95)));
  CHECK(identification_quantile(0.5, 0.95, 0.95) == -1);
  // An exact teacher (p = 1 in doubles: beta 50 at a gap of 5) settles the pair in one answer.
  CHECK(identification_lead(1.0, 0.999) == 1);
  CHECK(identification_quantile(1.0, 0.999, 0.99) == 1);
  CHECK_THROWS_AS(identification_lead(0.4, 0.95), ScenarioError);
}

TEST_CASE("the posterior, simulated answer by answer, agrees with the random walk's closed forms") {
  Rng rng(12);
  const int trials = 20000;
  for (const auto& [p, kappa] : {std::pair{0.75, 0.95}, std::pair{0.6, 0.99}, std::pair{0.9, 0.9}}) {
    const auto m = static_cast<double>(identification_lead(p, kappa));
    const double mean = identification_mean(p, kappa);
    // First passage to +m of a +-1 walk with drift 2p - 1: Var(N) = 4 m p (1 - p) / (2p - 1)^3.
    const double se = std::sqrt(4.0 * m * p * (1.0 - p) / std::pow(2.0 * p - 1.0, 3) / trials);
    const SimulatedIdentification sim = simulated_identification(p, kappa, 0.9, trials, rng);
    INFO("p " << p << " kappa " << kappa << " m " << m);
    CHECK(std::abs(sim.mean - mean) < 4.0 * se);
  }
  // The 90% quantile at p = 3/4: cdf(9) and cdf(11) lie 0.03 and 0.02 from 0.9, beyond 4 SE (0.0085) of an empirical cdf.
  CHECK(simulated_identification(0.75, 0.95, 0.9, trials, rng).quantile == 11);
  const SimulatedIdentification never = simulated_identification(0.5, 0.95, 0.9, trials, rng);
  CHECK(never.quantile == -1);
  CHECK(std::isinf(never.mean));
}
