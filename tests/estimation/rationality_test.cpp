// The paper's rationality estimator on hand-computed counts and every edge
// case, and the rationality posterior against brute-force enumeration.
#include "estimation/rationality.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <tuple>
#include <vector>

#include "belief/product_belief.h"
#include "model/environment.h"
#include "support/small_scenarios.h"

using namespace hublab;

namespace {

// `n` answers of teacher m on (winner, loser) preferring the winner, `wrong` preferring the loser.
void answer(AnswerCounts& c, int m, int winner, int loser, int right, int wrong) {
  for (int k = 0; k < right; ++k) c.add(m, loser, winner, 1);
  for (int k = 0; k < wrong; ++k) c.add(m, loser, winner, 0);
}

}  // namespace

TEST_CASE("the paper's estimator: the most asked pair, its majority, ln(1/P - 1), scaled to 1") {
  AnswerCounts c(3, 3);
  answer(c, 0, 2, 1, 8, 2);  // teacher 0: P = 0.2 on (1, 2)
  answer(c, 1, 2, 1, 6, 4);  // teacher 1: P = 0.4
  answer(c, 2, 0, 1, 5, 0);  // another pair, asked less: not used
  const auto e = estimate_rationality_paper(c);
  CHECK(e.item_a == 1);
  CHECK(e.item_b == 2);
  CHECK(e.better == 2);
  CHECK(e.pair_answers == 20);
  REQUIRE(e.teachers[0].defined);
  CHECK(e.teachers[0].beta_hat == Approx(std::log(4.0)));
  CHECK(e.teachers[1].beta_hat == Approx(std::log(1.5)));
  CHECK(e.teachers[0].scaled == Approx(1.0));
  CHECK(e.teachers[1].scaled == Approx(std::log(1.5) / std::log(4.0)));
  CHECK_FALSE(e.teachers[2].defined);  // never asked (1, 2)
  CHECK(e.teachers[2].note == "never asked items (1, 2), the most asked pair");
}

TEST_CASE("the paper's estimator names its reason in every edge case") {
  SECTION("no answers at all") {
    const auto e = estimate_rationality_paper(AnswerCounts(3, 2));
    CHECK(e.better == -1);
    CHECK_FALSE(e.teachers[0].defined);
    CHECK(e.note == "no teacher answered any query");
  }
  SECTION("a tied vote") {
    AnswerCounts c(2, 2);
    answer(c, 0, 0, 1, 3, 1);
    answer(c, 1, 1, 0, 3, 1);
    const auto e = estimate_rationality_paper(c);
    CHECK(e.better == -1);
    CHECK_FALSE(e.teachers[1].defined);
    CHECK(e.note == "the vote on items (0, 1), the most asked pair, is tied (4 each): no better item");
  }
  SECTION("never wrong and always wrong: continuity-corrected, finite, ordered") {
    AnswerCounts c(2, 2);
    answer(c, 0, 1, 0, 9, 0);  // never wrong
    answer(c, 1, 1, 0, 0, 3);  // always wrong (the majority is teacher 0's)
    const auto e = estimate_rationality_paper(c);
    REQUIRE(e.teachers[0].defined);
    CHECK(e.teachers[0].wrong_fraction == Approx(0.5 / 10.0));
    CHECK(e.teachers[0].beta_hat == Approx(std::log(19.0)));
    CHECK(e.teachers[1].wrong_fraction == Approx(3.5 / 4.0));
    CHECK(e.teachers[1].beta_hat < 0.0);  // worse than random: a negative estimate, not NaN
    CHECK(e.teachers[1].scaled == Approx(std::log(0.5 / 3.5) / std::log(19.0)));
    CHECK(e.teachers[0].note.find("never wrong in 9 answers") == 0);
  }
  SECTION("a teacher at chance gets 0, scaled against the one above it") {
    AnswerCounts c(2, 2);
    answer(c, 0, 1, 0, 2, 2);  // P = 0.5: beta-hat 0
    answer(c, 1, 1, 0, 2, 1);  // the majority (item 1, 4 votes to 3) is teacher 1's: P = 1/3
    const auto e = estimate_rationality_paper(c);
    REQUIRE(e.teachers[0].defined);
    CHECK(e.teachers[0].beta_hat == Approx(0.0).margin(1e-15));
    CHECK(e.teachers[0].scaled == Approx(0.0).margin(1e-15));
    CHECK(e.teachers[1].beta_hat == Approx(std::log(2.0)));
    CHECK(e.teachers[1].scaled == 1.0);
  }
}

TEST_CASE("the rationality posterior equals brute-force enumeration of (utility vector, betas)") {
  const Scenario sc = testing::irregular_scenario();  // 3 items, 12 utility vectors, 3 teachers
  const HubModel model(sc, Selection::Specific);
  const ProductBelief prior(model);
  const std::vector<double> candidates{0.0, 0.5, 2.0};
  const std::vector<double> candidate_prior{0.2, 0.3, 0.5};
  // A fixed sequence of answers: (teacher, first, second, label).
  std::vector<std::tuple<int, int, int, int>> answers;
  Rng rng(3);
  for (int k = 0; k < 40; ++k) {
    const int m = static_cast<int>(rng.below(3));
    const int i = static_cast<int>(rng.below(3));
    const int j = (i + 1 + static_cast<int>(rng.below(2))) % 3;
    const int label = static_cast<int>(rng.below(2));
    answers.emplace_back(m, i, j, label);
  }
  AnswerCounts counts(3, 3);
  for (const auto& [m, i, j, label] : answers) counts.add(m, i, j, label);
  const auto& w = prior.utility_weights();
  const auto post = rationality_posterior(counts, model.grid(), std::span<const double>(w.data(), static_cast<std::size_t>(w.size())), candidates,
                                          candidate_prior);
  // Brute force: every (v, c0, c1, c2), the product of every answer's likelihood.
  const auto& u = model.grid().utilities();
  std::vector<std::vector<double>> marginal(3, std::vector<double>(3, 0.0));
  double total = 0.0;
  for (Eigen::Index v = 0; v < u.rows(); ++v)
    for (int c0 = 0; c0 < 3; ++c0)
      for (int c1 = 0; c1 < 3; ++c1)
        for (int c2 = 0; c2 < 3; ++c2) {
          const int c[3] = {c0, c1, c2};
          double p = w[v] * candidate_prior[c0] * candidate_prior[c1] * candidate_prior[c2];
          for (const auto& [m, i, j, label] : answers)
            p *= preference_likelihood(candidates[static_cast<std::size_t>(c[m])], u(v, j), u(v, i)) * (label == 1 ? 1.0 : -1.0) +
                 (label == 1 ? 0.0 : 1.0);
          total += p;
          for (int m = 0; m < 3; ++m) marginal[static_cast<std::size_t>(m)][static_cast<std::size_t>(c[m])] += p;
        }
  for (int m = 0; m < 3; ++m) {
    double mean = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double exact = marginal[static_cast<std::size_t>(m)][static_cast<std::size_t>(k)] / total;
      INFO("teacher " << m << " candidate " << k);
      CHECK(post.probability[static_cast<std::size_t>(m)][static_cast<std::size_t>(k)] == Approx(exact).epsilon(1e-10));
      mean += exact * candidates[static_cast<std::size_t>(k)];
    }
    CHECK(post.mean[static_cast<std::size_t>(m)] == Approx(mean).epsilon(1e-10));
  }
}

TEST_CASE("the rationality posterior concentrates on the true beta") {
  const Scenario sc = testing::irregular_scenario();  // betas 0.7, 2 and 0
  const HubModel model(sc, Selection::Specific);
  const ProductBelief prior(model);
  Environment world(model, model.grid().state_from_index(7), 11);
  AnswerCounts counts(3, 3);
  for (int k = 0; k < 6000; ++k) counts.add(sc, world.step(model.query_action(k % 3)).observation);
  const std::vector<double> candidates{0.0, 0.35, 0.7, 1.4, 2.0, 4.0};
  const auto& w = prior.utility_weights();
  const auto post = rationality_posterior(counts, model.grid(), std::span<const double>(w.data(), static_cast<std::size_t>(w.size())), candidates);
  CHECK(post.mode[0] == 0.7);
  CHECK(post.mode[1] == 2.0);
  CHECK(post.mode[2] == 0.0);
  CHECK(post.probability[1][4] > 0.9);
}
