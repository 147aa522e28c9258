#include "policy/baselines.h"

#include <stdexcept>

namespace hublab {

OraclePolicy::OraclePolicy(const PolicyContext& ctx) : model_(ctx.model), truth_(), best_arm_(0) {
  if (ctx.truth == nullptr) throw std::invalid_argument("oracle: the true state is required");
  truth_ = *ctx.truth;
  best_arm_ = ctx.model.grid().best_arm(truth_);
}

Estimates OraclePolicy::estimates(const ProductBelief&) const {
  const auto& grid = model_.grid();
  Estimates e{grid.utilities().row(truth_.utility).transpose(), Eigen::VectorXd(grid.num_arms())};
  for (int k = 0; k < grid.num_arms(); ++k) e.arm_values[k] = grid.arm_value(truth_, k);
  return e;
}

}  // namespace hublab
