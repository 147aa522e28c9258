// The one arithmetic every exact posterior here normalises by, so that a
// factor or mean computed twice (or by two routes: belief/history_posteriors.h,
// belief/query_marginals.h) rounds alike.
#pragma once

#include <cmath>

namespace hublab {

// What normalising by `total` multiplies each weight by: 1 / total, unless
// that is not finite (an observation the parent all but rules out can have a
// total below 1 / DBL_MAX; its inverse would be +inf, turning weights into inf
// or NaN), in which case 0 says "divide instead". Multiplying lets the adds
// of a pass overlap instead of waiting on a division each.
inline double inverse_or_zero(double total) {
  const double inv = 1.0 / total;
  return std::isfinite(inv) ? inv : 0.0;
}

// w normalised by `total` (inverse: inverse_or_zero(total)).
inline double normalised(double w, double total, double inverse) { return inverse != 0.0 ? w * inverse : w / total; }

}  // namespace hublab
