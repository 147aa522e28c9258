#include "model/answer_table.h"

#include <cmath>

namespace hublab {

double sigmoid(double x) {
  if (x >= 0.0) return 1.0 / (1.0 + std::exp(-x));
  const double e = std::exp(x);
  return e / (1.0 + e);
}

double preference_likelihood(double beta, double u_winner, double u_loser) { return sigmoid(beta * (u_winner - u_loser)); }

AnswerTable::AnswerTable(const HypothesisGrid& grid) : grid_(grid), values_(grid.utility_values().size()) {
  const auto& values = grid.utility_values();
  for (int m = 0; m < grid.num_teachers(); ++m) {
    offset_.push_back(table_.size());
    for (double beta : grid.beta_values(m))
      for (double winner : values)
        for (double loser : values) table_.push_back(preference_likelihood(beta, winner, loser));
  }
}

double AnswerTable::winner_over_loser(std::size_t v, int teacher, int winner, int loser) const {
  const auto candidate = static_cast<std::size_t>(grid_.beta_level_of(v, teacher));
  return teacher_table(teacher)[entry(candidate, grid_.value_index(winner, grid_.level_of(v, winner)), grid_.value_index(loser, grid_.level_of(v, loser)))];
}

double AnswerTable::probability(std::size_t v, int teacher, int first, int second, int label) const {
  return label == 1 ? winner_over_loser(v, teacher, second, first) : winner_over_loser(v, teacher, first, second);
}

double AnswerTable::original_code_probability(std::size_t v, int teacher, int first, int second, int label) const {
  const double p = winner_over_loser(v, teacher, second, first);
  return label == 1 ? p : 1.0 - p;
}

}  // namespace hublab
