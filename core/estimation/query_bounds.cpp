#include "estimation/query_bounds.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "model/answer_table.h"
#include "scenario/scenario_error.h"

namespace hublab {

double worst_accuracy(const Scenario& sc, int teacher) {
  if (teacher < 0 || teacher >= sc.num_teachers()) {
    std::string why = "no teacher ";
    why += std::to_string(teacher);
    throw ScenarioError("teacher", why);
  }
  double gap = std::numeric_limits<double>::infinity();
  for (const QueryPair& q : sc.query_profile) {
    if (!(q.weight > 0.0)) continue;
    for (double a : sc.utility_levels[static_cast<std::size_t>(q.first)])
      for (double b : sc.utility_levels[static_cast<std::size_t>(q.second)])
        if (a != b) gap = std::min(gap, std::abs(a - b));
  }
  if (!std::isfinite(gap)) return 0.5;  // no posed pair can differ: every answer is a coin flip
  return preference_likelihood(sc.teachers[static_cast<std::size_t>(teacher)].beta, gap, 0.0);  // the better item named
}

namespace {

void check(double p, double kappa) {
  if (!(p > 0.0 && p <= 1.0)) throw ScenarioError("accuracy", "must be in (0, 1]");
  if (!(kappa > 0.0 && kappa < 1.0)) throw ScenarioError("confidence", "must be in (0, 1)");
}

}  // namespace

double paper_upper_bound(double r, double p, double kappa) {
  check(p, kappa);
  return r * (1.0 - p) / (p * kappa);
}

double markov_upper_bound(double r, double p, double kappa) {
  check(p, kappa);
  return r + r * (1.0 - p) / (p * (1.0 - kappa));
}

double paper_lower_bound(int num_items, double p, double kappa) {
  check(p, kappa);
  if (p == 1.0) return 0.0;  // log(1 - p) = -infinity: the printed formula gives -0
  return std::log(kappa / p) * num_items * (num_items - 1) / (2.0 * std::log(1.0 - p));
}

double markov_lower_bound(double pairs, double p, double kappa) {
  check(p, kappa);
  return kappa * pairs / p;
}

std::int64_t negative_binomial_quantile(int r, double p, double kappa) {
  check(p, kappa);
  if (r < 1) throw ScenarioError("r", "must be at least 1");
  if (p == 1.0) return r;
  // Pr(T = t) = C(t - 1, r - 1) p^r (1 - p)^(t - r), summed in log space from t = r.
  const double log_p = std::log(p), log_q = std::log1p(-p);
  double cdf = 0.0;
  for (std::int64_t t = r;; ++t) {
    const double d = static_cast<double>(t);
    cdf += std::exp(std::lgamma(d) - std::lgamma(static_cast<double>(r)) - std::lgamma(d - r + 1.0) + r * log_p + (d - r) * log_q);
    if (cdf >= kappa) return t;
    if (t > std::int64_t(1) << 40) throw ScenarioError("accuracy", "too low to reach the confidence in 2^40 queries");
  }
}

std::int64_t simulated_quantile(int r, double p, double kappa, int trials, Rng& rng) {
  check(p, kappa);
  if (r < 1) throw ScenarioError("r", "must be at least 1");
  if (trials < 1) throw ScenarioError("trials", "must be at least 1");
  std::vector<std::int64_t> totals;
  totals.reserve(static_cast<std::size_t>(trials));
  for (int k = 0; k < trials; ++k) {
    std::int64_t queries = 0;
    for (int correct = 0; correct < r;) {
      ++queries;
      if (rng.bernoulli(p)) ++correct;
    }
    totals.push_back(queries);
  }
  std::sort(totals.begin(), totals.end());
  const auto index = static_cast<std::size_t>(std::ceil(kappa * trials)) - 1;
  return totals[std::min(index, totals.size() - 1)];
}

std::int64_t identification_lead(double p, double kappa) {
  check(p, kappa);
  if (p < 0.5) throw ScenarioError("accuracy", "must be at least 1/2 (a worst accuracy is)");
  if (p == 0.5) return -1;
  const double step = std::log(p) - std::log1p(-p);  // +inf when p = 1: one answer settles it
  const double lead = std::ceil(std::log(kappa / (1.0 - kappa)) / step);
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(lead));
}

double identification_mean(double p, double kappa) {
  const std::int64_t m = identification_lead(p, kappa);
  return m < 0 ? std::numeric_limits<double>::infinity() : static_cast<double>(m) / (2.0 * p - 1.0);
}

std::int64_t identification_quantile(double p, double kappa, double level) {
  check(p, level);
  const std::int64_t m = identification_lead(p, kappa);
  if (m < 0) return -1;
  if (p == 1.0) return m;
  const double log_p = std::log(p), log_q = std::log1p(-p), dm = static_cast<double>(m);
  double cdf = 0.0;
  for (std::int64_t n = m;; n += 2) {
    const double d = static_cast<double>(n), up = (d + dm) / 2.0, down = (d - dm) / 2.0;
    cdf += std::exp(std::log(dm / d) + std::lgamma(d + 1.0) - std::lgamma(up + 1.0) - std::lgamma(down + 1.0) + up * log_p + down * log_q);
    if (cdf >= level) return n;
    if (n > std::int64_t(1) << 40) throw ScenarioError("accuracy", "too low to reach the confidence in 2^40 queries");
  }
}

SimulatedIdentification simulated_identification(double p, double kappa, double level, int trials, Rng& rng) {
  check(p, level);
  if (trials < 1) throw ScenarioError("trials", "must be at least 1");
  if (identification_lead(p, kappa) < 0) return {std::numeric_limits<double>::infinity(), -1};
  std::vector<std::int64_t> counts;
  counts.reserve(static_cast<std::size_t>(trials));
  double total = 0.0;
  for (int k = 0; k < trials; ++k) {
    // The posterior probability of the true order, by Bayes' rule on each answer.
    double posterior = 0.5;
    std::int64_t n = 0;
    while (posterior < kappa && n < (std::int64_t(1) << 32)) {
      ++n;
      const bool right = rng.bernoulli(p);
      const double like_true = right ? p : 1.0 - p, like_false = right ? 1.0 - p : p;
      posterior = posterior * like_true / (posterior * like_true + (1.0 - posterior) * like_false);
    }
    counts.push_back(n);
    total += static_cast<double>(n);
  }
  std::sort(counts.begin(), counts.end());
  const auto index = static_cast<std::size_t>(std::ceil(level * trials)) - 1;
  return {total / trials, counts[std::min(index, counts.size() - 1)]};
}

}  // namespace hublab
