// The exact Bayesian belief over the hypothesis grid, kept as a product.
//
// The prior is a product of a factor over utility vectors and one factor per
// arm over its candidate distributions. An arm pull's likelihood d_k(item)
// depends only on arm k's distribution, and a teacher's answer's likelihood
// sigmoid(beta * (u_j - u_i)) only on the utility vector (the pair's and the
// teacher's probabilities do not depend on the state and cancel). So Bayes'
// rule multiplies a single factor each step, and the posterior stays an exact
// product: memory and time scale with |U| + K * D instead of |U| * D^K, and a
// grid of 6 items at 5 levels with 8 arms at resolution 4 (about 10^21 joint
// states) costs a few hundred kilobytes.
//
// When some teachers' rationality is unknown, the utility factor is over
// utility hypotheses (a utility vector and a beta for each such teacher; see
// scenario/grid.h): answers depend on both, pulls on neither, so the product
// form and everything below hold unchanged, and the agent learns who is an
// expert from the same answers that teach it the utilities.
//
// Because u and every d_k are independent under the posterior,
//   E[u . d_k] = E[u] . E[d_k]   and   E[(u . d_k)^2] = <E[u u^T], E[d_k d_k^T]>,
// which gives each arm's expected value and standard deviation exactly.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "belief/parallel_for.h"
#include "belief/value_order.h"
#include "model/hub_model.h"
#include "random/rng.h"

namespace hublab {

class ProductBelief {
 public:
  // The prior of the model's scenario. Keeps a pointer to `model`, which must outlive the belief.
  explicit ProductBelief(const HubModel& model);

  // Bayes' rule for one step's observation. Throws std::domain_error, leaving
  // the belief unchanged, if the observation has probability zero under it.
  void update(int action, const Observation& obs);
  void update_arm(int arm, int item);
  void update_preference(int teacher, int pair, int label);

  const HubModel& model() const { return *model_; }
  // Posterior probability of each utility hypothesis (sums to 1).
  const Eigen::VectorXd& utility_weights() const { return utility_; }
  // Posterior probability of each candidate distribution of `arm` (sums to 1).
  const Eigen::VectorXd& arm_weights(int arm) const { return arms_[static_cast<std::size_t>(arm)]; }

  // Posterior probability of each utility level of `item`.
  Eigen::VectorXd item_marginal(int item) const;
  // Posterior probability of each of the teacher's candidate betas (one entry, 1, when its beta is known).
  Eigen::VectorXd beta_marginal(int teacher) const;
  // The teacher's posterior mean beta (its beta when known).
  double mean_beta(int teacher) const;
  // Posterior mean utility of every item.
  Eigen::VectorXd mean_utility() const;
  // Posterior mean distribution of `arm`.
  Eigen::VectorXd mean_distribution(int arm) const;
  // Posterior mean and standard deviation of the arm's expected utility dot(u, d_k).
  double arm_value_mean(int arm) const;
  double arm_value_sd(int arm) const;
  // E[u u^T] under the posterior (N x N): one pass over the utility hypotheses.
  Eigen::MatrixXd utility_second_moment() const;
  // arm_value_sd given utility_second_moment(), so that every arm's shares one pass.
  double arm_value_sd(int arm, const Eigen::MatrixXd& utility_second_moment) const;
  Eigen::VectorXd arm_value_means() const;
  // The arm with the highest posterior mean value (lowest index on ties).
  int best_arm() const;
  // For each arm, the posterior probability that it is a best arm: the
  // expectation of 1{v_k = max_j v_j} / #{arms attaining the max}, so ties
  // (arms of equal value, within kValueTieTolerance relative) share and the
  // probabilities sum to 1. Exact: for each utility vector the arms' values
  // are independent, and the tie count's generating function is a product of
  // one linear factor per arm. Time |U| * D * (log D + K) plus K^2 per group
  // of tied values, |U| counting utility vectors (hypotheses that differ
  // only in betas are summed first). `order`, the grid's ValueOrder, saves
  // the sort (the same result, bit for bit); null: sorted here. The utility
  // vectors are swept in pieces of kBestArmPiece, each its own sum, added in
  // order: `parallel` may run the pieces at once (the same result).
  Eigen::VectorXd best_arm_probabilities(const ValueOrder* order = nullptr, const ParallelFor& parallel = {}) const;
  static constexpr std::size_t kBestArmPiece = 1024;
  static constexpr double kValueTieTolerance = hublab::kValueTieTolerance;
  // The inner steps of one best_arm_probabilities(): each utility vector adds
  // its D distributions' weights for K arms, and each tie group forms and
  // divides a polynomial of up to K factors (K^2), so |U| D K + G K^2 with G
  // the tie groups of `order` (the log D sort aside), or the worst case
  // |U| D K^2 (every value distinct) without one. About 0.6 ns each natively
  // (7,000 arms, |U| = 8, D = 3, 14 groups: 6.9e8 steps, 0.39 s; docs/RELIABILITY.md).
  static double best_arm_probabilities_work(const HypothesisGrid& grid, const ValueOrder* order = nullptr) {
    const double k = grid.num_arms();
    const double vectors = static_cast<double>(grid.num_plain_utility_vectors());
    const double d = static_cast<double>(grid.num_distributions());
    const double groups = order ? static_cast<double>(order->num_groups()) : vectors * d;
    return (order ? vectors * d * k : 0.0) + groups * k * k;
  }
  // Each utility vector's posterior probability (summed over the betas of hypotheses that share it).
  Eigen::VectorXd plain_utility_weights() const;
  // E[max_k v_k]: the posterior mean of the best arm's value (what an agent
  // that knew the state would earn per step). Exact: for each utility vector
  // the arms' values are independent, so P(max <= x) = prod_k P(v_k <= x).
  // Time |U| * D * (log D + K), |U| counting utility vectors; `order` as for
  // best_arm_probabilities.
  double expected_best_value(const ValueOrder* order = nullptr) const;

  // Joint probability of one grid state.
  double probability(const HubState& s) const;
  // The most probable state (the product of each factor's mode; lowest index on ties).
  HubState map_state() const;
  // A state drawn from the posterior: one draw for the utility, then one per arm.
  HubState sample(Rng& rng) const;
  // Shannon entropy of the joint posterior in nats (the sum of the factors').
  double entropy() const;
  double utility_entropy() const;
  double arm_entropy(int arm) const;

 private:

  const HubModel* model_;  // a pointer, so that beliefs can be copied and assigned
  Eigen::VectorXd utility_;
  std::vector<Eigen::VectorXd> arms_;
  Eigen::VectorXd scratch_;
};

}  // namespace hublab
