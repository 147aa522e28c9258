// Confidence intervals for a mean from a small number of runs: the two-sided
// Student-t interval mean +- t_{(1+level)/2, n-1} * sd / sqrt(n), with the
// exact t quantile (not a table rounded to three decimals: with 5 seeds the
// table's 2.776 for 2.7764451 moves the band's edge in the third decimal the
// explorer shows). Used by the explorer's many-seeds mode through the module;
// the CLI's figures are means with standard errors (summary.h).
//
// The t distribution's CDF is written with the regularized incomplete beta
// function, P(|T| > t) = I_{df/(df+t^2)}(df/2, 1/2) in the tails and
// 1 - I_{t^2/(df+t^2)}(1/2, df/2) near the centre, evaluated by its continued
// fraction (modified Lentz); the quantile solves the smaller tail by Newton
// steps safeguarded by bisection. Relative accuracy about 1e-12 for
// df <= 1e5 (the tests check 1e-12 against mpmath); beyond, the log-gamma
// differences of the incomplete beta's prefactor lose digits (about 1e-7 at
// df = 1e10), where the normal quantile is as good.
#pragma once

#include <cstddef>
#include <vector>

namespace hublab {

// Regularized incomplete beta I_x(a, b), 0 <= x <= 1, a, b > 0.
double incomplete_beta(double x, double a, double b);

// P(T <= t) for Student's t with df > 0 (finite) degrees of freedom; throws
// std::invalid_argument otherwise.
double student_t_cdf(double t, double df);

// The p-quantile of Student's t: the t with student_t_cdf(t, df) = p, for
// 0 < p < 1 and df > 0. Throws std::invalid_argument outside that range.
double student_t_quantile(double p, double df);

struct MeanInterval {
  double mean = 0.0;
  double lo = 0.0;  // the interval's edges; equal to the mean for one value
  double hi = 0.0;
};

// Per column j of a row-major rows x width table: the interval of column j's
// mean over the rows. Throws std::invalid_argument when values.size() is not
// rows * width, rows is 0 or level is outside (0, 1).
std::vector<MeanInterval> column_intervals(const std::vector<double>& values, std::size_t rows, std::size_t width, double level);

}  // namespace hublab
