#include "policy/policy.h"

namespace hublab {

Estimates posterior_mean_estimates(const ProductBelief& belief) {
  return {belief.mean_utility(), belief.arm_value_means()};
}

Estimates Policy::estimates(const ProductBelief& belief) const { return posterior_mean_estimates(belief); }

}  // namespace hublab
