// Gauss-Legendre rules on [0, 1]: sum over n of weight_n f(node_n) equals the
// integral of f over [0, 1] for every polynomial f of degree < 2 m (m nodes).
// The best-arm sweep (ProductBelief::best_arm_probabilities) integrates the
// tie polynomial with them.
//
// Computed with arithmetic alone (the Chebyshev-like first guess by a cosine
// series of our own, then Newton's method on the three-term recurrence), not
// with the C library's cos, whose last bits differ between glibc and the
// Emscripten runtime: the same nodes natively and in wasm, so the same
// probabilities bit for bit. Reference: Golub and Welsch (1969) for the rule;
// Numerical Recipes, section 4.6, for this computation.
#pragma once

#include <cstddef>
#include <vector>

namespace hublab {

struct GaussLegendreRule {
  std::vector<double> nodes;    // ascending in (0, 1)
  std::vector<double> weights;  // positive, summing to 1
};

// The rule of `m` >= 1 nodes.
GaussLegendreRule gauss_legendre_rule(std::size_t m);

}  // namespace hublab
