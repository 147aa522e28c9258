// Gauss-Legendre rules integrate polynomials of degree < 2m exactly (to
// rounding): checked on every monomial, against hand-known rules, and beyond
// their degree to show the test can fail.
#include "belief/gauss_legendre.h"

#include <catch2/catch.hpp>
#include <cmath>

using namespace hublab;

namespace {
double integrate_power(const GaussLegendreRule& r, int j) {
  double s = 0.0;
  for (std::size_t n = 0; n < r.nodes.size(); ++n) s += r.weights[n] * std::pow(r.nodes[n], j);
  return s;
}
}  // namespace

TEST_CASE("a Gauss-Legendre rule of m nodes integrates x^j over [0, 1] exactly for j < 2m") {
  for (std::size_t m = 1; m <= 40; ++m) {
    INFO("m = " << m);
    const GaussLegendreRule r = gauss_legendre_rule(m);
    REQUIRE(r.nodes.size() == m);
    double total = 0.0;
    for (std::size_t n = 0; n < m; ++n) {
      CHECK(r.nodes[n] > 0.0);
      CHECK(r.nodes[n] < 1.0);
      if (n > 0) CHECK(r.nodes[n] > r.nodes[n - 1]);
      CHECK(r.nodes[n] + r.nodes[m - 1 - n] == Approx(1.0).margin(1e-15));  // symmetric about 1/2
      CHECK(r.weights[n] > 0.0);
      total += r.weights[n];
    }
    CHECK(total == Approx(1.0).margin(4e-15));
    for (int j = 0; j < static_cast<int>(2 * m); ++j) CHECK(integrate_power(r, j) == Approx(1.0 / (j + 1)).epsilon(1e-13));
    // Degree 2m is beyond it: the error of the m-node rule on x^(2m) is (m!)^4 / ((2m+1) ((2m)!)^3) > 0.
    if (m <= 6) CHECK(std::abs(integrate_power(r, static_cast<int>(2 * m)) - 1.0 / (2 * m + 1)) > 1e-8);
  }
  // By hand: one node at 1/2 of weight 1; two at 1/2 -+ sqrt(3)/6 of weight 1/2 each.
  CHECK(gauss_legendre_rule(1).nodes[0] == 0.5);
  CHECK(gauss_legendre_rule(1).weights[0] == Approx(1.0).margin(1e-16));
  const GaussLegendreRule two = gauss_legendre_rule(2);
  CHECK(two.nodes[0] == Approx(0.5 - std::sqrt(3.0) / 6.0).margin(1e-16));
  CHECK(two.weights[1] == Approx(0.5).margin(1e-16));
  CHECK_THROWS(gauss_legendre_rule(0));
}
