// The value of asking the same query action several times in a row and then
// exploiting: what KG(*) values per observation and what ATS's repeats option
// compares its search with.
//
// One answer of a teacher whose rationality is unknown says little; several
// say much (whether the teacher is consistent), so the value of information of
// a query is not concave in the number of answers (Frazier and Powell,
// "Paradoxes in learning and the marginal value of information", Decision
// Analysis 2010). The quantity here is
//
//   B_m(a) = E[ max_k E[u . d_k | belief, m answers of a] ]
//
// over the predictive distribution of the m answers, with d_k arm k's
// posterior mean distribution (u and d are independent under the posterior).
//
// Exact enumeration. Given the utility hypothesis h, a query action's answers
// are independent and identically distributed, and an answer is one of T
// outcome types "i preferred to j", with probability c_ij P_h(i over j): c_ij
// the chance that the pair asked is {i, j} (1 for the pair the agent chose,
// else the profile's weights of (i, j) and (j, i)). The answers' order does
// not change the posterior, so only the multiset n = (n_t) of outcome types
// matters, with probability multinomial(m; n) prod_t (c_t P_h(t))^(n_t):
//
//   B_m(a) = sum_{|n| = m} max_k sum_h w_h multinomial(m; n) prod_t (c_t P_h(t))^(n_t) (u_h . d_k).
//
// Hypotheses that differ only in other teachers' betas answer alike, so they
// are summed first (groups: the teacher's candidate beta and the utility
// vector). The multisets of size <= m are C(m + T, T); a count is enumerated
// when that times the groups is within kExactWork, else (and for arm pulls, or
// a teacher drawn at random) B_m is estimated from `samples` sequences drawn
// from the posterior predictive (one state drawn per sequence, then its m
// outcomes) in the caller's random stream.
#pragma once

#include <limits>
#include <vector>

#include "belief/history_posteriors.h"
#include "belief/product_belief.h"
#include "model/hub_model.h"
#include "policy/step_work.h"
#include "random/rng.h"

namespace hublab {

// Which shapes of stopping plan compete besides one question's
// (RepeatedQueries::best_stopping_plan).
struct StoppingKinds {
  bool pulls = false;         // pulling one arm until stopping pays
  bool cross_checks = false;  // the best question asked in turn of a second teacher
};

class RepeatedQueries {
 public:
  explicit RepeatedQueries(const HubModel& model);

  // Multisets times groups enumerated for one action and count at most.
  static constexpr double kExactWork = 4e6;
  // Multisets times answer classes of one stopping plan at most: it is valued
  // at every step for every query action, each multiset costing a pass over
  // the classes per outcome type and arm.
  static constexpr double kStoppingWork = 5e5;

  // The bytes one takes for counts up to max_repeats: a posterior per answer of
  // a sampled sequence, and the enumeration's sums (a row of arm values per
  // group, at most the grid's |U|; a weight per group and level).
  static double memory_bytes(const GridCounts& grid, int max_repeats);

  // The work of expected_best_after for every action of `scenario`'s HUB
  // (specific selection) at the counts doubling_counts(max_repeats) with
  // `samples` sequences where sampled: KG(*)'s step beyond the one-step
  // lookahead, for the cost model (policy/step_work.h). Exact counts: the
  // groups' arm values (|H| K N), then per multiset a product over the
  // groups and, at each count, G K; sampled ones: per sequence a state drawn
  // and a posterior per outcome.
  static StepWork step_work(const Scenario& scenario, int max_repeats, int samples);

  // Whether B_m(action) is computed exactly for m answers.
  bool exact(int action, int m) const;

  // B_m(action) for each m of `counts` (each >= 1, ascending: sampled ones
  // share their sequences). `samples` (>= 1) and `rng` serve the sampled
  // estimates only; exact ones draw nothing.
  std::vector<double> expected_best_after(const ProductBelief& belief, int action, const std::vector<int>& counts, int samples,
                                          Rng& rng) const;

  // The best plan "ask query action a, m times, then exploit the posterior for
  // the rest of the episode" over every query action and m in {2, 4, ..., <=
  // max_repeats} valued exactly, as
  //   V = -sum_{i < m} gamma^i c_a + gamma^m B_m(a) sum_{i < H - m} gamma^i
  // with H = steps_left (m < H only). A plan of no queries at all is worth
  // max_k E[u . d_k] sum_{i < H} gamma^i; both are values of policies the
  // agent can follow. Sampled values are left out: their noise, maximised over
  // actions and counts, overstates the best plan (docs/ATS.md measures it).
  struct Plan {
    // The plan's first action: its query action, an arm (a pull plan), or a cross-check's first question
    // (either teacher's); -1: none (max_repeats < 2, too few steps left, nothing exact, or none beats stalling).
    int action = -1;
    int repeats = 0;  // a fixed plan's count; a stopping plan's most steps after the cut (answers, pulls, or both teachers' answers together)
    bool stopping = false;  // asks (or pulls) until stopping is worth more (best_stopping_plan), not a fixed count
    double value = -std::numeric_limits<double>::infinity();
    int partner = -1;  // a cross-check's other question (cross_check_value); -1: one action
  };
  Plan best_plan(const ProductBelief& belief, int steps_left, double gamma, int max_repeats) const;

  // Optimal stopping on one query action's answers: "ask a; after each answer,
  // either exploit the posterior for the rest of the episode or ask a again,
  // whichever is worth more; at most max_asks answers". A fixed plan of m <=
  // max_asks answers is one of its policies, so it is worth at least as much;
  // it also stops early once a teacher has shown itself consistent or random,
  // which a fixed count cannot (docs/ATS.md). Exact, by backward induction over
  // the multisets of answers (the posterior depends on the counts alone):
  //   V(n) = max( g^s S(H - s) max_k sum_h w_h L_h(n) (u_h . d_k),
  //               -g^s c_a Z(n) + sum_t V(n + e_t) )     (the second for s < max_asks)
  // with s = |n|, L_h(n) = prod_t (c_t P_h(t))^(n_t) the chance of one answer
  // sequence with these counts under h, Z(n) = sum_h w_h L_h(n) and S(x) =
  // sum_{i < x} g^i; the plan's value is the second term at n = 0 (it asks at
  // least once). Hypotheses whose answers to a are alike (the same probability
  // of every outcome type) are summed first. The most answers is cut to what
  // fits kStoppingWork (multisets times those classes), to steps_left and to
  // counts whose multisets key into 64 bits; 0 when not even one fits, or for
  // pulls and teachers drawn at random: then -inf.
  // `answers`, when given, receives that cut: the most answers valued.
  double stopping_value(const ProductBelief& belief, int action, int steps_left, double gamma, int max_asks, int* answers = nullptr) const;
  // The bytes of one stopping plan's memo of multisets' values at most.
  static constexpr double kStoppingMemoBytes = 48.0 * kStoppingWork;
  // The best stopping plan over every query action (repeats: its most answers
  // after the work cut), among those worth more than spending 1 to max_asks
  // steps (the uncut count: the stricter test) on answers that say nothing and
  // then exploiting. Where every
  // arm's mean value is negative, a question that costs nothing is worth more
  // than a pull for the delay alone; such a plan would stall forever, each
  // step's plan beating the search, and never pull to learn the arms (measured
  // on the paper's instance, docs/ATS.md).
  //
  // `kinds` adds plans of two more shapes: with pulls, the arms' stopping
  // plans (pull_stopping_value) compete, unguarded (a pull earns while it
  // teaches, so it cannot stall); with cross_checks, the best question's plan
  // asked in turn with the same question of each other teacher
  // (cross_check_value), guarded against both questions' stalls.
  Plan best_stopping_plan(const ProductBelief& belief, int steps_left, double gamma, int max_asks, StoppingKinds kinds = {}) const;

  // Optimal stopping on two teachers' answers (query actions a and b, of
  // different teachers; best_stopping_plan passes the same question of both,
  // any two questions are valued alike): "ask a or b; after each answer,
  // exploit, or ask a or b again, whichever is worth most; at most max_asks
  // answers in all". A teacher who agrees with another is probably not
  // answering at random, which one teacher's answers alone can only show
  // slowly (a random teacher is consistent with itself by chance 1 in 2^k
  // times, and the single plans then trust it: task 304 of the paper's
  // instance). Exact: the induction of stopping_value over the multisets of
  // both teachers' outcome types, the classes alike in both teachers' answers,
  // and at each multiset the better of the two questions. Cut like
  // stopping_value (both teachers' types count); -inf for pulls, a teacher
  // drawn at random, or one teacher twice. `answers` receives the cut, `first`
  // the plan's first question (a or b).
  double cross_check_value(const ProductBelief& belief, int a, int b, int steps_left, double gamma, int max_asks, int* answers = nullptr,
                           int* first = nullptr) const;

  // Optimal stopping on one arm's pulls: "pull `arm`; after each item seen,
  // either exploit the posterior for the rest of the episode or pull it again,
  // whichever is worth more; at most max_pulls pulls". The value of trying an
  // arm that is probably worse for long enough to tell, which a tree whose
  // leaves exploit after a few steps does not see (one item of an arm moves
  // little; several settle its distribution). Exact, the same induction as
  // stopping_value's over the multisets of items seen, with the classes the
  // arm's possible distributions d (weight w_d), a pull's reward u . d and
  // exploiting worth max(u . d_n, max_{k != arm} u . d_k) per step, u the
  // posterior mean utility (the items say nothing about the utilities, which
  // the posterior keeps independent of the arms). Cut like stopping_value;
  // -inf for a query action. `pulls`, when given, receives the cut.
  double pull_stopping_value(const ProductBelief& belief, int arm, int steps_left, double gamma, int max_pulls, int* pulls = nullptr) const;

 private:
  // A query action's outcome types: the winner and loser and the chance c_t of the pair.
  struct OutcomeType {
    int winner, loser;
    double pair_probability;
  };
  std::vector<OutcomeType> outcome_types(int action) const;
  // Sums w_h (u_h . d_k) into the teacher's groups (group_values_) and their types' probabilities (group_probability_).
  void group(const ProductBelief& belief, int teacher, const std::vector<OutcomeType>& types) const;
  // The same over several teachers: groups alike in all their betas, type t asked of teachers[asked_of[t]].
  void group(const ProductBelief& belief, const std::vector<int>& teachers, const std::vector<OutcomeType>& types,
             const std::vector<int>& asked_of) const;
  // The grouped hypotheses merged into classes that answer alike (the same chance of every type):
  // their summed arm values (rows), the types' chances, and their mass.
  struct Classes {
    Eigen::MatrixXd values, chance;
    Eigen::VectorXd mass;
  };
  Classes answer_classes(const std::vector<OutcomeType>& types) const;
  // Optimal stopping over the answers of `actions` (questions of distinct teachers): stopping_value for
  // one, cross_check_value for two. `first` receives the plan's first question.
  double questions_value(const ProductBelief& belief, const std::vector<int>& actions, int steps_left, double gamma, int max_asks, int* answers,
                         int* first) const;
  std::vector<double> exact_best_after(const ProductBelief& belief, int action, const std::vector<int>& counts) const;
  std::vector<double> sampled_best_after(const ProductBelief& belief, int action, const std::vector<int>& counts, int samples,
                                         Rng& rng) const;

  const HubModel& model_;
  std::vector<std::size_t> plain_key_;  // [h]: the index of its utility vector (the items' levels in mixed radix)
  std::size_t plain_vectors_ = 1;
  mutable HistoryPosteriors posteriors_;  // the sampled sequences' posteriors, slot i after i outcomes
  // The enumeration's scratch: per group, sum_h w_h (u_h . d_k) (rows) and P_h(t) (rows, one column per type).
  mutable Eigen::MatrixXd group_values_, group_probability_;
  mutable Eigen::VectorXd group_mass_;  // per group, sum_h w_h
  mutable std::vector<int> group_of_key_;
};

// 2, 4, 8, ... up to max_repeats (empty when max_repeats < 2).
std::vector<int> doubling_counts(int max_repeats);

}  // namespace hublab
