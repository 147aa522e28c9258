// The likelihood of a teacher's answer, written once: every belief (the exact
// ProductBelief, the tree's HistoryPosteriors, the original code's particle
// filter) and the planning model read it from here.
//
// A teacher of rationality beta asked to compare items w and l names w with
//   P(w over l) = sigmoid(beta (u_w - u_l)).
// Label 1 means the pair's second item was preferred. For label 0 the
// likelihood is the sigmoid of the negated gap, never 1 - P(label 1): for a
// large beta and a large gap P(label 1) rounds to 1, and 1 - 1 = 0 would make
// an answer the teacher can give impossible (beta 50, gap 10: exp(-500) is
// representable, 1 - P is not).
//
// Under a utility hypothesis v the likelihood depends on v only through the
// teacher's beta (its candidate, when the beta is unknown) and the utility
// values of the two items. So the table is indexed by (teacher, candidate,
// winner's value, loser's value) over the G distinct utility values of the
// scenario's levels (HypothesisGrid::utility_values): M x C x G^2 doubles,
// which does not grow with the items, the pairs or |U| (the paper's instance:
// G = 3). belief_memory_bytes counts it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "scenario/grid.h"

namespace hublab {

// sigmoid(beta (u_winner - u_loser)): the probability that a teacher of
// rationality `beta` prefers the item of utility u_winner to the one of
// u_loser. The one formula of an answer's likelihood.
double preference_likelihood(double beta, double u_winner, double u_loser);

// Numerically stable logistic function 1 / (1 + exp(-x)).
double sigmoid(double x);

class AnswerTable {
 public:
  // Tabulates every teacher's likelihoods over `grid`'s values and candidate
  // betas. Keeps a reference to `grid`, which must outlive the table.
  explicit AnswerTable(const HypothesisGrid& grid);

  // Teacher m's table, whose entry entry(candidate, winner's value index,
  // loser's value index) (HypothesisGrid::value_index) is the likelihood.
  const double* teacher_table(int teacher) const { return table_.data() + offset_[static_cast<std::size_t>(teacher)]; }
  std::size_t entry(std::size_t candidate, std::size_t winner_value, std::size_t loser_value) const {
    return (candidate * values_ + winner_value) * values_ + loser_value;
  }
  std::size_t num_values() const { return values_; }

  // P(label | utility hypothesis v, teacher, pair (first, second)), label 1
  // meaning `second` was preferred.
  double probability(std::size_t v, int teacher, int first, int second, int label) const;

  // The original code's arithmetic, for the emulation of its particle filter
  // (belief/particle_belief.h) only: label 0 as 1 - P(label 1), which the
  // comment above rules out for exact beliefs.
  double original_code_probability(std::size_t v, int teacher, int first, int second, int label) const;

 private:
  double winner_over_loser(std::size_t v, int teacher, int winner, int loser) const;

  const HypothesisGrid& grid_;
  std::size_t values_;  // G
  std::vector<double> table_;
  std::vector<std::size_t> offset_;  // [teacher]: where its table starts
};

}  // namespace hublab
