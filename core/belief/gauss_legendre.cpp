#include "belief/gauss_legendre.h"

#include <cmath>
#include <stdexcept>

namespace hublab {
namespace {

constexpr double kPi = 3.14159265358979323846;

// cos(theta) for theta in [0, pi] by its Taylor series (terms to theta^60: past double precision there).
double cosine(double theta) {
  const double x2 = theta * theta;
  double term = 1.0, sum = 1.0;
  for (int k = 1; k <= 30; ++k) {
    term *= -x2 / static_cast<double>((2 * k - 1) * (2 * k));
    sum += term;
  }
  return sum;
}

// P_m(x) and its derivative, by (j + 1) P_{j+1} = (2j + 1) x P_j - j P_{j-1}.
void legendre(std::size_t m, double x, double& p, double& dp) {
  double p0 = 1.0, p1 = x;
  for (std::size_t j = 1; j < m; ++j) {
    const double p2 = (static_cast<double>(2 * j + 1) * x * p1 - static_cast<double>(j) * p0) / static_cast<double>(j + 1);
    p0 = p1;
    p1 = p2;
  }
  p = m == 0 ? 1.0 : p1;
  dp = static_cast<double>(m) * (x * p1 - p0) / (x * x - 1.0);
}

}  // namespace

GaussLegendreRule gauss_legendre_rule(std::size_t m) {
  if (m == 0) throw std::invalid_argument("gauss_legendre_rule: needs at least one node");
  GaussLegendreRule rule;
  rule.nodes.resize(m);
  rule.weights.resize(m);
  // The roots are symmetric about 0: the upper half by Newton's method, the lower half mirrored.
  for (std::size_t i = 0; i < (m + 1) / 2; ++i) {
    double x = cosine(kPi * (static_cast<double>(i) + 0.75) / (static_cast<double>(m) + 0.5));
    double p = 0.0, dp = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      legendre(m, x, p, dp);
      const double next = x - p / dp;
      if (next == x) break;
      x = next;
    }
    legendre(m, x, p, dp);
    const double w = 2.0 / ((1.0 - x * x) * dp * dp);
    // On [0, 1]: t = (1 -+ x) / 2, weight w / 2; ascending t.
    rule.nodes[i] = (1.0 - x) / 2.0;
    rule.nodes[m - 1 - i] = (1.0 + x) / 2.0;
    rule.weights[i] = rule.weights[m - 1 - i] = w / 2.0;
  }
  if (m % 2 == 1) rule.nodes[m / 2] = 0.5;  // the middle root is 0 exactly
  return rule;
}

}  // namespace hublab
