// What a person (or a plot) wants to know of a belief at one moment, computed
// once: the numbers of the trace files, the web page's curves and the wasm
// module's typed arrays all come from this one summary.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "belief/product_belief.h"

namespace hublab {

struct BeliefSummary {
  double entropy = 0.0;                 // of the joint posterior, in nats
  int best_arm = 0;                     // highest posterior mean value (lowest index on ties)
  Eigen::VectorXd mean_utility;         // per item
  Eigen::VectorXd utility_sd;           // per item: posterior sd of its utility
  std::vector<Eigen::VectorXd> item_marginals;  // per item: probability of each of its levels
  Eigen::VectorXd arm_value_mean;       // per arm: E[u . d_k]
  Eigen::VectorXd arm_value_sd;         // per arm: sd of u . d_k
  Eigen::VectorXd arm_best_probability; // per arm: ProductBelief::best_arm_probabilities
};

// `order`: the grid's ValueOrder if the caller keeps one (the same numbers,
// faster). `parallel`: the front end's threads for the best-arm sweep's
// pieces (belief/parallel_for.h: the same numbers).
BeliefSummary summarize_belief(const ProductBelief& belief, const ValueOrder* order = nullptr, const ParallelFor& parallel = {});

}  // namespace hublab
