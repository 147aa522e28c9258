// Simulation-based calibration (Talts, Betancourt, Simpson, Vehtari and
// Gelman, 2018) of the exact belief, the simulator and the observation model
// together: draw a state from the prior, simulate an episode of the random
// policy from it, update the belief; then the true value's rank under the
// posterior is uniform, for every item's utility and every arm's value, if and
// only if (for such tests' power) the three agree. The posteriors are
// discrete, so the rank is the randomised probability integral transform
// P(X < x) + V P(X = x), V ~ U(0, 1), uniform on (0, 1) exactly.
//
// Each statistic's 10,000 ranks in 10 bins are tested with chi-square at
// alpha = 0.001 (9 degrees of freedom: critical value 27.877), fixed seed.
// The same test rejects a belief that assumes the teachers 4x as rational as
// they are, so it has the power to see a wrong likelihood.
#include <catch2/catch.hpp>
#include <map>
#include <span>

#include "belief/product_belief.h"
#include "model/hub_model.h"
#include "random/rng.h"
#include "support/small_scenarios.h"

using namespace hublab;

namespace {

constexpr int kDraws = 10000;
constexpr int kSteps = 20;
constexpr int kBins = 10;
constexpr double kCritical = 27.877;  // chi-square, 9 df, upper 0.001 quantile

std::span<const double> span_of(const Eigen::VectorXd& w) { return {w.data(), static_cast<std::size_t>(w.size())}; }

// The randomised PIT of x under a discrete distribution (value -> probability).
double randomised_pit(const std::map<double, double>& dist, double x, double v) {
  double below = 0.0, at = 0.0;
  for (const auto& [value, p] : dist) {
    if (std::abs(value - x) <= 1e-9) at += p;
    else if (value < x) below += p;
  }
  return below + v * at;
}

double chi_square(const std::vector<double>& u) {
  std::vector<double> counts(kBins, 0.0);
  for (double x : u) counts[std::min(kBins - 1, static_cast<int>(x * kBins))] += 1.0;
  const double expected = static_cast<double>(u.size()) / kBins;
  double stat = 0.0;
  for (double c : counts) stat += (c - expected) * (c - expected) / expected;
  return stat;
}

// One chi-square statistic per item utility, then per arm value. The world
// runs on `world`; the belief updates with `belief_model` (the same, or wrong).
std::vector<double> calibration(const HubModel& world, const HubModel& belief_model, std::uint64_t seed) {
  const HypothesisGrid& grid = world.grid();
  const int n = grid.num_items(), k = grid.num_arms();
  std::vector<std::vector<double>> ranks(static_cast<std::size_t>(n + k));
  Rng rng(seed);
  const ProductBelief prior(world);
  for (int draw = 0; draw < kDraws; ++draw) {
    HubState s;
    s.utility = static_cast<std::uint32_t>(rng.categorical(span_of(prior.utility_weights())));
    for (int a = 0; a < k; ++a) {
      const auto d = rng.categorical(span_of(prior.arm_weights(a)));
      s.arms.push_back(static_cast<std::uint32_t>(d));
    }
    ProductBelief belief(belief_model);
    for (int t = 0; t < kSteps; ++t) {
      const int action = static_cast<int>(rng.below(static_cast<std::uint64_t>(world.num_actions())));
      const Observation o = world.sample_observation(s, action, rng);
      belief.update(action, o);
    }
    const auto& u = grid.utilities();
    const auto& dists = grid.distributions();
    const Eigen::VectorXd& wu = belief.utility_weights();
    for (int i = 0; i < n; ++i) {
      std::map<double, double> marginal;
      for (Eigen::Index v = 0; v < wu.size(); ++v) marginal[u(v, i)] += wu[v];
      const double v01 = rng.uniform();
      ranks[static_cast<std::size_t>(i)].push_back(randomised_pit(marginal, u(s.utility, i), v01));
    }
    for (int a = 0; a < k; ++a) {
      std::map<double, double> value;
      const Eigen::VectorXd& wd = belief.arm_weights(a);
      for (Eigen::Index v = 0; v < wu.size(); ++v)
        for (Eigen::Index d = 0; d < wd.size(); ++d) value[u.row(v).dot(dists.row(d))] += wu[v] * wd[d];
      const double v01 = rng.uniform();
      ranks[static_cast<std::size_t>(n + a)].push_back(randomised_pit(value, grid.arm_value(s, a), v01));
    }
  }
  std::vector<double> stats;
  for (const auto& r : ranks) stats.push_back(chi_square(r));
  return stats;
}

}  // namespace

TEST_CASE("the exact belief is calibrated: posterior ranks of the truth are uniform (SBC)") {
  const Scenario sc = testing::irregular_scenario();
  const HubModel model(sc, Selection::Specific);
  const auto stats = calibration(model, model, 20261214);
  for (std::size_t j = 0; j < stats.size(); ++j) {
    INFO((j < sc.items.size() ? "utility of item " : "value of arm ") << (j < sc.items.size() ? j : j - sc.items.size()));
    CHECK(stats[j] < kCritical);
  }
}

TEST_CASE("the calibration test rejects a belief with the wrong teacher rationality") {
  const Scenario sc = testing::irregular_scenario();
  Scenario wrong = sc;
  for (auto& t : wrong.teachers) t.beta *= 4.0;
  const HubModel world(sc, Selection::Specific), believed(wrong, Selection::Specific);
  const auto stats = calibration(world, believed, 20261214);
  double worst = 0.0;
  for (std::size_t i = 0; i < sc.items.size(); ++i) worst = std::max(worst, stats[i]);
  CHECK(worst > kCritical);
}
