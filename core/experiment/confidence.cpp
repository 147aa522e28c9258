#include "experiment/confidence.h"

#include "experiment/summary.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace hublab {
namespace {

// The continued fraction of I_x(a, b) (its even and odd terms), by the
// modified Lentz method; converges fast for x < (a + 1) / (a + b + 2).
double beta_fraction(double x, double a, double b) {
  constexpr double kTiny = 1e-300;
  constexpr double kEps = 1e-15;  // about 4.5 ulps of 1: the step has converged
  double c = 1.0;
  double d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 10000; ++m) {
    const double m2 = 2.0 * m;
    // Even step: d_{2m} = m (b - m) x / ((a + 2m - 1)(a + 2m)).
    double coef = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
    d = 1.0 + coef * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + coef / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    // Odd step: d_{2m+1} = -(a + m)(a + b + m) x / ((a + 2m)(a + 2m + 1)).
    coef = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
    d = 1.0 + coef * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + coef / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double step = d * c;
    h *= step;
    if (std::fabs(step - 1.0) < kEps) break;
  }
  return h;
}

}  // namespace

double incomplete_beta(double x, double a, double b) {
  if (!(a > 0.0) || !(b > 0.0) || !(x >= 0.0) || !(x <= 1.0)) throw std::invalid_argument("incomplete_beta: needs 0 <= x <= 1 and a, b > 0");
  if (x == 0.0 || x == 1.0) return x;
  // x^a (1-x)^b / (a B(a, b)), in logs.
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_fraction(x, a, b) / a;
  return 1.0 - front * beta_fraction(1.0 - x, b, a) / b;  // the symmetry I_x(a, b) = 1 - I_{1-x}(b, a)
}

namespace {

// P(T > t) for t >= 0, without cancellation at either end: from I_{df/(df+t^2)}(df/2, 1/2) in the
// far tail, and from 1/2 - I_{t^2/(df+t^2)}(1/2, df/2) / 2 near the centre (where df / (df + t^2)
// rounds to 1). t / sqrt(df) is formed first so that t^2 overflows only beyond any double quantile.
double upper_tail(double t, double df) {
  const double r = t / std::sqrt(df);
  if (r > 1e150) return 0.0;
  const double r2 = r * r;
  if (r2 < 1.0) return 0.5 - 0.5 * incomplete_beta(r2 / (1.0 + r2), 0.5, 0.5 * df);
  return 0.5 * incomplete_beta(1.0 / (1.0 + r2), 0.5 * df, 0.5);
}

}  // namespace

double student_t_cdf(double t, double df) {
  if (!(df > 0.0) || !std::isfinite(df)) throw std::invalid_argument("student_t_cdf: df must be positive and finite");
  if (std::isnan(t)) return t;
  if (std::isinf(t)) return t > 0 ? 1.0 : 0.0;
  const double tail = upper_tail(std::fabs(t), df);
  return t > 0 ? 1.0 - tail : tail;
}

double student_t_quantile(double p, double df) {
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("student_t_quantile: p must lie in (0, 1)");
  if (!(df > 0.0) || !std::isfinite(df)) throw std::invalid_argument("student_t_quantile: df must be positive and finite");
  if (p == 0.5) return 0.0;
  // Solve P(T > t) = q for t > 0, q the smaller tail: exact for p near 0 (no 1 - p), and p > 1/2 gives
  // q = 1 - p without rounding (Sterbenz).
  const double q = p < 0.5 ? p : 1.0 - p;
  const double sign = p < 0.5 ? -1.0 : 1.0;
  // Closed forms where they exist (also the tests' references).
  if (df == 1.0) return sign * std::tan(M_PI * (0.5 - q));
  if (df == 2.0) return sign * (1.0 - 2.0 * q) / std::sqrt(2.0 * q * (1.0 - q));
  // Bracket [lo, hi] with tail(hi) <= q, then Newton steps kept inside the bracket.
  double lo = 0.0, hi = 1.0;
  while (upper_tail(hi, df) > q) {
    lo = hi;
    hi *= 2.0;
    if (hi > 1e150 * std::sqrt(df)) return sign * std::numeric_limits<double>::infinity();  // beyond what this evaluates
  }
  const double log_norm = std::lgamma(0.5 * (df + 1.0)) - std::lgamma(0.5 * df) - 0.5 * std::log(df * M_PI);
  double t = 0.5 * (lo + hi);
  for (int i = 0; i < 300; ++i) {
    const double f = upper_tail(t, df) - q;  // decreasing in t
    if (f == 0.0) return sign * t;
    if (f > 0) lo = t; else hi = t;
    const double density = std::exp(log_norm - 0.5 * (df + 1.0) * std::log1p((t / std::sqrt(df)) * (t / std::sqrt(df))));
    double next = t + f / density;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // Newton left the bracket (or the density underflowed): bisect
    if (std::fabs(next - t) <= 1e-15 * std::fabs(next) || hi - lo <= 1e-15 * hi) return sign * next;
    t = next;
  }
  return sign * t;
}

std::vector<MeanInterval> column_intervals(const std::vector<double>& values, std::size_t rows, std::size_t width, double level) {
  if (rows == 0) throw std::invalid_argument("column_intervals: needs at least one row");
  if (values.size() != rows * width)
    throw std::invalid_argument("column_intervals: " + std::to_string(values.size()) + " values are not " + std::to_string(rows) + " rows of " + std::to_string(width));
  if (!(level > 0.0 && level < 1.0)) throw std::invalid_argument("column_intervals: level must lie in (0, 1)");
  // One quantile for every column (they share n).
  const double q = rows > 1 ? student_t_quantile(0.5 * (1.0 + level), static_cast<double>(rows - 1)) : 0.0;
  std::vector<MeanInterval> out(width);
  std::vector<double> column(rows);
  for (std::size_t j = 0; j < width; ++j) {
    for (std::size_t i = 0; i < rows; ++i) column[i] = values[i * width + j];
    const double mean = mean_of(column), half = q * standard_error(column);
    out[j] = {mean, mean - half, mean + half};
  }
  return out;
}

}  // namespace hublab
