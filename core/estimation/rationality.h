// Estimating teachers' rationality (Boltzmann beta) from their answers.
//
// Two estimators over the same counts of answers:
//
// 1. The paper's (Theorem 4.1 and section 4.2): take the most frequently
//    asked pair of items, decide its better item by majority vote over every
//    teacher's answers, let P_m be teacher m's fraction of wrong answers on
//    it, and beta-hat_m = ln(1 / P_m - 1) = beta_m * |u_i - u_j|, a value on
//    the pair's unknown scale; rescaled so that the largest is 1. Every edge
//    case (no answers, a tied vote, a teacher never asked the pair, P_m = 0
//    or 1) has a defined result and a note that says why, never NaN.
//
// 2. The exact posterior over each teacher's beta on a grid of candidate
//    values, jointly with the utility vector, from the same answers: the
//    likelihood of all answers given (u, beta_1, ..., beta_M) factorises over
//    teachers, so p(beta_m = b | answers) is proportional to
//      sum_u p(u) L_m(u, b) prod_{m' != m} sum_{b'} p(b') L_m'(u, b'),
//    with L_m(u, b) = prod over m's answers of sigmoid(b * (u_winner - u_loser)).
//    Its betas are absolute (the grid fixes the utilities' scale).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "model/hub_model.h"
#include "scenario/grid.h"

namespace hublab {

// Each teacher's answers, counted per unordered pair of items.
class AnswerCounts {
 public:
  AnswerCounts(int num_items, int num_teachers);
  // One answer of teacher `teacher` on items (first, second): label 1 when
  // `second` was preferred (the query profile's convention).
  void add(int teacher, int first, int second, int label);
  // An observation of an episode: answers are counted, arm pulls ignored.
  void add(const Scenario& scenario, const Observation& observation);

  int num_items() const { return items_; }
  int num_teachers() const { return teachers_; }
  // Teacher m's answers on {i, j} (any order), and how many of them preferred `winner` (i or j).
  int answers(int m, int i, int j) const;
  int preferred(int m, int winner, int loser) const;
  // Every teacher's answers on {i, j}.
  int answers_on_pair(int i, int j) const;

 private:
  std::size_t slot(int m, int winner, int loser) const;
  int items_, teachers_;
  std::vector<int> preferred_;  // [teacher][winner][loser]: times winner was preferred to loser
};

// The paper's estimate of one teacher.
struct PaperTeacherEstimate {
  bool defined = false;  // beta_hat is an estimate (else `note` says why not)
  double beta_hat = 0.0;  // ln(1 / P - 1): beta times the pair's utility gap
  double scaled = 0.0;    // beta_hat over the largest teacher's (which a strict majority makes > 0)
  int answers = 0;        // on the chosen pair
  int wrong = 0;          // of them, preferring the majority's worse item
  double wrong_fraction = 0.0;  // P as used (continuity-corrected at 0 and 1)
  std::string note;
};

struct PaperRationalityEstimate {
  int item_a = -1, item_b = -1;  // the most asked pair (lowest indices among ties); -1: no answers
  int better = -1;               // its better item by majority; -1 if the vote tied
  int pair_answers = 0;
  std::string note;              // why no teacher has an estimate, if so
  std::vector<PaperTeacherEstimate> teachers;
};

// The paper's estimator on `counts`. A teacher never wrong (P = 0) or always
// wrong (P = 1) in n answers gets P = (wrong + 1/2) / (n + 1) instead (a
// continuity correction: finite, and ordered like the evidence), with a note.
PaperRationalityEstimate estimate_rationality_paper(const AnswerCounts& counts);

// The posterior of each teacher's beta over `candidates` (each >= 0, a prior
// weight per candidate in `candidate_prior`, uniform if empty), jointly with
// the utility vector of `grid` under `utility_prior` (one weight per utility
// vector; the exact belief's prior).
struct RationalityPosterior {
  std::vector<double> candidates;
  std::vector<std::vector<double>> probability;  // [teacher][candidate]
  std::vector<double> mean;                      // posterior mean of each teacher's beta
  std::vector<double> mode;                      // the most probable candidate (lowest on ties)
};
RationalityPosterior rationality_posterior(const AnswerCounts& counts, const HypothesisGrid& grid, std::span<const double> utility_prior,
                                           const std::vector<double>& candidates, const std::vector<double>& candidate_prior = {});

}  // namespace hublab
