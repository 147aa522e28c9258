// The original code's particle filter: prior coverage as Poisson sampling
// predicts, observations the particles rule out removed, agreement with the
// exact posterior when the filter is large, and a collapse left unchanged.
#include "belief/particle_belief.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <set>
#include <vector>

#include "belief/product_belief.h"
#include "scenario/presets.h"
#include "support/small_scenarios.h"

using namespace hublab;

TEST_CASE("the filter's prior covers the share of states that sampling with replacement predicts") {
  // The paper's instance: 10,000 draws over 5,832 equally likely states leave
  // exp(-10000 / 5832) = 18% of them without a particle (PROTOCOL.md section 2).
  const Scenario sc = load_preset("paper-recommendation");
  const HubModel model(sc, Selection::Specific);
  const ParticleBelief filter(model, 10000, 1);
  const double states = 5832.0, expected = states * (1.0 - std::exp(-10000.0 / states));
  // The count of covered states has sd below sqrt(states / 4): 4 of them is a wide margin.
  CHECK(std::abs(static_cast<double>(filter.distinct_states()) - expected) < 4.0 * std::sqrt(states / 4.0));
}

TEST_CASE("the count of distinct states equals a count of the particles' states after resampling") {
  // Brute force: the set of (utility, arms) tuples, at the prior and after each of eight observations
  // (pulls and answers: resampling copies states, so the count can only fall).
  const Scenario sc = testing::irregular_scenario();
  const HubModel model(sc, Selection::Specific);
  ParticleBelief filter(model, 3000, 6);
  Rng world(7);
  const HubState truth = model.grid().state_of(sc.tasks[0]);
  const auto brute_force = [&] {
    std::set<std::vector<std::uint32_t>> states;
    for (std::size_t i = 0; i < filter.size(); ++i) {
      std::vector<std::uint32_t> s{filter.utility(i)};
      s.insert(s.end(), filter.arms(i), filter.arms(i) + model.num_arms());
      states.insert(s);
    }
    return states.size();
  };
  const std::size_t prior = brute_force();
  std::size_t before = prior;
  CHECK(filter.distinct_states() == before);
  for (int t = 0; t < 8; ++t) {
    const int action = t % model.num_actions();
    filter.update(action, model.sample_observation(truth, action, world));
    const std::size_t now = brute_force();
    CHECK(filter.distinct_states() == now);
    CHECK(now <= before);
    before = now;
  }
  CHECK(before < prior);  // the checks above saw the count change
}

TEST_CASE("after an observation no particle remains that cannot produce it") {
  const Scenario sc = testing::irregular_scenario();
  const HubModel model(sc, Selection::Specific);
  ParticleBelief filter(model, 5000, 2);
  Observation pull;
  pull.item = 1;
  filter.update(0, pull);  // arm 0 produced item 1
  for (std::size_t i = 0; i < filter.size(); ++i) REQUIRE(model.grid().distributions()(filter.arms(i)[0], 1) > 0.0);
  CHECK(filter.collapses() == 0);
}

TEST_CASE("a large filter's marginals match the exact posterior") {
  const Scenario sc = testing::irregular_scenario();
  const HubModel model(sc, Selection::Specific);
  ProductBelief exact(model);
  const int n = 200000;
  ParticleBelief filter(model, n, 3);
  Rng world(4);
  const HubState truth = model.grid().state_of(sc.tasks[0]);
  for (int t = 0; t < 6; ++t) {
    const int action = t % model.num_actions();
    const Observation o = model.sample_observation(truth, action, world);
    exact.update(action, o);
    filter.update(action, o);
  }
  // Utility-vector marginal: each frequency within 5 binomial standard errors of the exact weight.
  std::vector<double> freq(model.grid().num_utility_vectors(), 0.0);
  for (std::size_t i = 0; i < filter.size(); ++i) freq[filter.utility(i)] += 1.0 / n;
  for (std::size_t v = 0; v < freq.size(); ++v) {
    const double p = exact.utility_weights()[static_cast<Eigen::Index>(v)];
    INFO("utility vector " << v << ": exact " << p << ", filter " << freq[v]);
    // The prior draw and six resamplings each add at most p (1 - p) / n of variance to the
    // frequency: 5 standard errors of sqrt(7 p (1 - p) / n).
    CHECK(std::abs(freq[v] - p) < 5.0 * std::sqrt(7.0 * p * (1.0 - p) / n) + 1e-12);
  }
}

TEST_CASE("an observation no particle explains leaves the particles as they were") {
  const Scenario sc = testing::irregular_scenario();
  const HubModel model(sc, Selection::Specific);
  // A one-particle filter whose arm-0 distribution gives some item probability 0 (the first seed that does).
  std::uint64_t seed = 5;
  int item = -1;
  for (; item < 0; ++seed) {
    const ParticleBelief probe(model, 1, seed);
    for (int i = 0; i < sc.num_items(); ++i)
      if (model.grid().distributions()(probe.arms(0)[0], i) == 0.0) item = i;
  }
  ParticleBelief filter(model, 1, seed - 1);
  const std::uint32_t before = filter.arms(0)[0];
  Observation impossible;
  impossible.item = item;
  filter.update(0, impossible);
  CHECK(filter.collapses() == 1);
  CHECK(filter.arms(0)[0] == before);
  CHECK(filter.distinct_states() == 1);
}
