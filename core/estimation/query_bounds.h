// The paper's query-complexity bounds (Theorems 3.2 and 3.3, Appendix A),
// corrected versions, and the exact distribution they are about.
//
// Both theorems count queries to a teacher whose answers are correct with
// probability p, the worst case over teachers and utility gaps:
// p = min sigmoid(beta * Delta) over the smallest positive gap Delta.
//
// Theorem 3.2 (upper): "the maximum number of queries t to learn U with
// confidence kappa is t <= r (1 - p) / (p kappa)", r the correct answers
// needed. The proof starts from Pr(X = t) >= kappa, a point probability where
// a confidence needs Pr(X <= t) >= kappa, and the bound falls as kappa rises.
// It is wrong: with r = 1, p = 1/2, kappa = 0.99 it promises 1.01 queries,
// while one query is correct only half the time. Markov's inequality on the
// failures X ~ NegBinom(r, p), used the right way round, gives
// Pr(X >= x) <= E[X] / x, so r + r (1 - p) / (p (1 - kappa)) queries suffice.
//
// Theorem 3.3 (lower): "the minimum number of queries to get a correct
// answer for each of the N (N - 1) / 2 pairs with confidence kappa is
// t >= log(kappa / p) N (N - 1) / (2 log(1 - p))". The proof again uses a
// point probability ((1 - p)^t p); for any confidence kappa above p the bound
// is negative (vacuous: log(kappa / p) > 0 > log(1 - p)), below p it is a small
// fraction of the n pairs' one query each. Querying each pair until a
// correct answer, the total is T ~ NegBinom(n, p) trials for n pairs, and
// Pr(T <= t) = Pr(Binomial(t, p) >= n) <= t p / n (Markov), so reaching
// confidence kappa needs t >= kappa n / p.
#pragma once

#include <cstdint>
#include <vector>

#include "random/rng.h"
#include "scenario/scenario.h"

namespace hublab {

// The worst accuracy of teacher m over the scenario's query profile: sigmoid(beta_m
// * smallest positive utility gap between the two items of any posed pair, over
// the grid's levels). 1/2 for beta 0; 1/2 also when no posed pair can differ.
double worst_accuracy(const Scenario& scenario, int teacher);

// Theorem 3.2 as printed, and the corrected bound on total queries.
double paper_upper_bound(double r, double p, double kappa);
double markov_upper_bound(double r, double p, double kappa);
// Theorem 3.3 as printed (n pairs: N (N - 1) / 2), and the corrected bound.
double paper_lower_bound(int num_items, double p, double kappa);
double markov_lower_bound(double pairs, double p, double kappa);

// The smallest t with Pr(T <= t) >= kappa, T the trials until the r-th success
// at success probability p (the exact answer both theorems bound). 0 < p <= 1,
// r >= 1, 0 < kappa < 1.
std::int64_t negative_binomial_quantile(int r, double p, double kappa);

// Simulated: trials until r successes, `trials` times; the empirical
// kappa-quantile (the smallest t covering a kappa share of the trials).
std::int64_t simulated_quantile(int r, double p, double kappa, int trials, Rng& rng);

// What a learner can observe (unlike the theorems' correct answers): the
// queries until the exact posterior names the better item of one pair with
// probability at least kappa. One pair at the worst gap, so each answer is
// right with probability p >= 1/2 and the pair's order is the only unknown
// (equal prior): the posterior log-odds of the true order move by
// +-log(p / (1 - p)) per answer, and reach log(kappa / (1 - kappa)) once the
// right answers lead the wrong ones by
//   m = max(1, ceil(log(kappa / (1 - kappa)) / log(p / (1 - p)))).
// The queries N until then are the first passage of a simple random walk to
// +m: E[N] = m / (2p - 1) (Wald), Pr(N = n) = (m / n) C(n, (n + m) / 2)
// p^((n + m) / 2) (1 - p)^((n - m) / 2) for n = m, m + 2, ... (the ballot
// theorem). For p = 1/2 (beta 0) the posterior never moves: never.

// m, the lead needed; -1 when p = 1/2 (never).
std::int64_t identification_lead(double p, double kappa);
// E[N]; +infinity when p = 1/2.
double identification_mean(double p, double kappa);
// The smallest n with Pr(N <= n) >= level; -1 when p = 1/2.
std::int64_t identification_quantile(double p, double kappa, double level);
// Simulated by the posterior itself (Bayes' rule on the two orders, answer by
// answer), `trials` times: the mean and the empirical level-quantile of N; -1
// and +infinity when p = 1/2. Each trial stops after 2^32 answers at most.
struct SimulatedIdentification {
  double mean = 0.0;
  std::int64_t quantile = 0;
};
SimulatedIdentification simulated_identification(double p, double kappa, double level, int trials, Rng& rng);

}  // namespace hublab
