// The answer table against the formula it tabulates, entry by entry and bit
// for bit, on grids whose items share some utility values and not others.
#include "model/answer_table.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "model/hub_model.h"
#include "scenario/presets.h"
#include "support/small_scenarios.h"

using namespace hublab;

TEST_CASE("the answer table holds sigmoid(beta (u_winner - u_loser)) for every hypothesis, teacher and pair") {
  for (const Scenario& sc : {testing::irregular_scenario(), testing::hidden_beta_scenario(), load_preset("paper-recommendation")}) {
    INFO(sc.name);
    const HubModel model(sc, Selection::Specific);
    const auto& grid = model.grid();
    const AnswerTable& table = model.answers();
    // Distinct values: each level of each item is one of them, and no value twice.
    for (int i = 0; i < grid.num_items(); ++i)
      for (int l = 0; l < static_cast<int>(grid.levels(i).size()); ++l)
        CHECK(grid.utility_values()[grid.value_index(i, l)] == grid.levels(i)[static_cast<std::size_t>(l)]);
    for (std::size_t g = 1; g < grid.utility_values().size(); ++g) CHECK(grid.utility_values()[g] > grid.utility_values()[g - 1]);
    const auto& u = grid.utilities();
    for (std::size_t v = 0; v < grid.num_utility_vectors(); ++v)
      for (int m = 0; m < model.num_teachers(); ++m)
        for (const auto& q : sc.query_profile) {
          const auto r = static_cast<Eigen::Index>(v);
          const double beta = grid.teacher_beta(v, m);
          const double second = sigmoid(beta * (u(r, q.second) - u(r, q.first)));
          const double first = sigmoid(beta * (u(r, q.first) - u(r, q.second)));
          CHECK(table.probability(v, m, q.first, q.second, 1) == second);
          CHECK(table.probability(v, m, q.first, q.second, 0) == first);
          CHECK(table.original_code_probability(v, m, q.first, q.second, 1) == second);
          CHECK(table.original_code_probability(v, m, q.first, q.second, 0) == 1.0 - second);
        }
  }
}

TEST_CASE("label 0 of a near-certain answer stays possible: the sigmoid of the negated gap, not 1 - p") {
  // The paper's expert (beta 50) on the largest gap (8 against -2): exp(-500) is a double, 1 - (1 - exp(-500)) is 0.
  CHECK(preference_likelihood(50.0, -2.0, 8.0) > 0.0);
  CHECK(preference_likelihood(50.0, -2.0, 8.0) == Approx(std::exp(-500.0)).epsilon(1e-12));
  CHECK(1.0 - preference_likelihood(50.0, 8.0, -2.0) == 0.0);
  CHECK(preference_likelihood(0.0, 3.0, -2.0) == 0.5);
  CHECK(preference_likelihood(0.7, 2.0, -1.0) == Approx(std::exp(0.7 * 2.0) / (std::exp(0.7 * 2.0) + std::exp(0.7 * -1.0))));
}
