// Naive HUB inference (the paper's Algorithm 1): explore at random for T
// steps, estimate the arms and utilities once, then pull the estimated best
// arm forever.
//
// Exploration: each step a fair coin chooses between pulling a uniformly
// random arm and querying the chosen teacher (the pair comes from the query
// profile). Estimation, on this run's own data only:
//   D^(c, i)  = count(c, i) / count(c)          (an arm never pulled: uniform)
//   P^(i > j) = wins(i over j) / answers({i, j})  (a pair never asked: 1/2)
//   Delta_ij  = logit(P^(i > j)) / beta          (P^ clamped to [eps, 1 - eps]:
//                                                 all-one-way answers would
//                                                 give an infinite gap)
//   (x, y)    = argmax Delta_xy,  U^(y) = u_min,
//   U^(i)     = u_max / (u_max - u_min) * Delta_iy + u_min   ("paper", line 17)
// where u_min and u_max are the lowest and highest utility levels of the grid.
//
// estimator=original reproduces the original code's differences (PROTOCOL.md
// section 2): U^(i) = u_min + (u_max - u_min) * Delta_iy / Delta_xy, and a
// pair with exactly one answer preferring its second item gets P^ = 1 - eps.
// pool=1 reproduces its pooling bug: run r (0-based) estimates from r * T
// extra exploration steps drawn from the true world besides its own T, as if
// the data of the task's earlier runs were kept (it reads the true state).
#pragma once

#include <vector>

#include "policy/policy.h"
#include "policy/policy_entry.h"
#include "random/rng.h"

namespace hublab {

enum class NaiveEstimator { Paper, Original };

struct NaiveOptions {
  int exploration_steps = 50;  // T
  int teacher = 0;             // 0-based index of the teacher queried
  NaiveEstimator estimator = NaiveEstimator::Paper;
  double eps = 1e-6;           // clamp of P^ away from 0 and 1
  bool pool = false;           // emulate the original's pooling across runs
};

// Exploration counts. wins[i][j]: answers preferring item i to item j.
struct NaiveData {
  std::vector<std::vector<int>> item_counts;  // [arm][item]
  std::vector<std::vector<int>> wins;         // [item][item]
  NaiveData(int num_arms, int num_items);
  void add(const HubModel& model, int action, const Observation& obs, int teacher);
};

// Algorithm 1's estimates from `data` for a teacher of rationality `beta` > 0.
Estimates naive_estimate(const NaiveData& data, const HubModel& model, double beta, const NaiveOptions& options);

class NaivePolicy : public Policy {
 public:
  NaivePolicy(const PolicyContext& ctx, const NaiveOptions& options);
  int act(const ProductBelief& belief) override;
  void observe(int action, const Observation& obs) override;
  Estimates estimates(const ProductBelief& belief) const override;
  // Its phase: exploring (step t of T) or exploiting (the arm and the estimates).
  PolicyInsight inspect() const override;

 private:
  void estimate();

  const HubModel& model_;
  NaiveOptions options_;
  Rng rng_;
  NaiveData data_;
  int steps_taken_ = 0;
  int last_act_step_ = 0;  // 1-based step of the last act(), 0 before the first
  int run_ = 0;
  const HubState* truth_ = nullptr;
  bool estimated_ = false;
  Estimates estimates_;
  int exploit_arm_ = 0;
};

// "naive": options T, teacher (default: the teacher of median beta), estimator, eps, pool.
PolicyEntry naive_policy_entry();

}  // namespace hublab
