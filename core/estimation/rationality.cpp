#include "estimation/rationality.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hublab {

AnswerCounts::AnswerCounts(int num_items, int num_teachers) : items_(num_items), teachers_(num_teachers) {
  if (num_items < 2 || num_teachers < 1) throw std::invalid_argument("AnswerCounts: needs two items and a teacher");
  preferred_.assign(static_cast<std::size_t>(num_teachers) * static_cast<std::size_t>(num_items) * static_cast<std::size_t>(num_items), 0);
}

std::size_t AnswerCounts::slot(int m, int winner, int loser) const {
  if (m < 0 || m >= teachers_ || winner < 0 || winner >= items_ || loser < 0 || loser >= items_ || winner == loser)
    throw std::out_of_range("AnswerCounts: teacher or items out of range");
  return (static_cast<std::size_t>(m) * static_cast<std::size_t>(items_) + static_cast<std::size_t>(winner)) * static_cast<std::size_t>(items_) +
         static_cast<std::size_t>(loser);
}

void AnswerCounts::add(int teacher, int first, int second, int label) {
  if (label != 0 && label != 1) throw std::invalid_argument("AnswerCounts: a label is 0 or 1");
  ++preferred_[label == 1 ? slot(teacher, second, first) : slot(teacher, first, second)];
}

void AnswerCounts::add(const Scenario& scenario, const Observation& o) {
  if (!o.is_query()) return;
  const QueryPair& q = scenario.query_profile.at(static_cast<std::size_t>(o.pair));
  add(o.teacher, q.first, q.second, o.label);
}

int AnswerCounts::answers(int m, int i, int j) const { return preferred(m, i, j) + preferred(m, j, i); }
int AnswerCounts::preferred(int m, int winner, int loser) const { return preferred_[slot(m, winner, loser)]; }

int AnswerCounts::answers_on_pair(int i, int j) const {
  int n = 0;
  for (int m = 0; m < teachers_; ++m) n += answers(m, i, j);
  return n;
}

namespace {

std::string pair_text(int i, int j) {
  std::string text = "items (";
  text += std::to_string(i);
  text += ", ";
  text += std::to_string(j);
  return text + ")";
}

// log sigmoid(x), without overflow at either end.
double log_sigmoid(double x) { return x >= 0.0 ? -std::log1p(std::exp(-x)) : x - std::log1p(std::exp(x)); }

// log of sum exp(x) over `x`; -infinity for an empty or all -infinity range.
double log_sum_exp(std::span<const double> x) {
  double top = -std::numeric_limits<double>::infinity();
  for (double v : x) top = std::max(top, v);
  if (top == -std::numeric_limits<double>::infinity()) return top;
  double sum = 0.0;
  for (double v : x) sum += std::exp(v - top);
  return top + std::log(sum);
}

}  // namespace

PaperRationalityEstimate estimate_rationality_paper(const AnswerCounts& counts) {
  PaperRationalityEstimate e;
  e.teachers.resize(static_cast<std::size_t>(counts.num_teachers()));
  for (int i = 0; i < counts.num_items(); ++i)
    for (int j = i + 1; j < counts.num_items(); ++j)
      if (counts.answers_on_pair(i, j) > e.pair_answers) {
        e.item_a = i;
        e.item_b = j;
        e.pair_answers = counts.answers_on_pair(i, j);
      }
  const auto undefined_all = [&e](const std::string& why) {
    e.note = why;
    for (auto& t : e.teachers) t.note = why;
    return e;
  };
  if (e.pair_answers == 0) return undefined_all("no teacher answered any query");
  const int i = e.item_a, j = e.item_b;
  int votes_i = 0, votes_j = 0;
  for (int m = 0; m < counts.num_teachers(); ++m) {
    votes_i += counts.preferred(m, i, j);
    votes_j += counts.preferred(m, j, i);
  }
  if (votes_i == votes_j)
    return undefined_all("the vote on " + pair_text(i, j) + ", the most asked pair, is tied (" + std::to_string(votes_i) + " each): no better item");
  e.better = votes_i > votes_j ? i : j;
  const int worse = e.better == i ? j : i;
  double largest = -std::numeric_limits<double>::infinity();
  for (int m = 0; m < counts.num_teachers(); ++m) {
    PaperTeacherEstimate& t = e.teachers[static_cast<std::size_t>(m)];
    t.answers = counts.answers(m, i, j);
    t.wrong = counts.preferred(m, worse, e.better);
    if (t.answers == 0) {
      t.note = "never asked " + pair_text(i, j) + ", the most asked pair";
      continue;
    }
    t.wrong_fraction = static_cast<double>(t.wrong) / t.answers;
    if (t.wrong == 0 || t.wrong == t.answers) {
      t.wrong_fraction = (t.wrong + 0.5) / (t.answers + 1.0);
      t.note = std::string(t.wrong == 0 ? "never" : "always") + " wrong in " + std::to_string(t.answers) +
               " answers: P = (wrong + 1/2) / (answers + 1) instead of " + (t.wrong == 0 ? "0" : "1");
    }
    t.defined = true;
    t.beta_hat = std::log((1.0 - t.wrong_fraction) / t.wrong_fraction);  // ln(1/P - 1)
    largest = std::max(largest, t.beta_hat);
  }
  // A strict majority means some teacher was right more often than wrong
  // (P < 1/2, also after the correction), so the largest estimate is above 0.
  for (auto& t : e.teachers)
    if (t.defined) t.scaled = t.beta_hat / largest;
  return e;
}

RationalityPosterior rationality_posterior(const AnswerCounts& counts, const HypothesisGrid& grid, std::span<const double> utility_prior,
                                           const std::vector<double>& candidates, const std::vector<double>& candidate_prior) {
  const std::size_t nu = grid.num_utility_vectors(), nc = candidates.size();
  const auto teachers = static_cast<std::size_t>(counts.num_teachers());
  if (counts.num_items() != grid.num_items()) throw std::invalid_argument("rationality_posterior: counts and grid disagree on the items");
  if (utility_prior.size() != nu) throw std::invalid_argument("rationality_posterior: one prior weight per utility vector");
  if (nc == 0) throw std::invalid_argument("rationality_posterior: no candidate betas");
  if (!candidate_prior.empty() && candidate_prior.size() != nc) throw std::invalid_argument("rationality_posterior: one prior weight per candidate");
  for (double b : candidates)
    if (!(b >= 0.0) || !std::isfinite(b)) throw std::invalid_argument("rationality_posterior: candidate betas must be finite and >= 0");
  std::vector<double> log_prior(nc);
  for (std::size_t c = 0; c < nc; ++c) log_prior[c] = std::log(candidate_prior.empty() ? 1.0 : candidate_prior[c]);
  const auto& u = grid.utilities();
  // log L_m(v, c) + log p(c), then log Z_m(v) = log sum_c of it.
  std::vector<double> joint(teachers * nu * nc), log_z(teachers * nu);
  for (std::size_t m = 0; m < teachers; ++m)
    for (std::size_t v = 0; v < nu; ++v) {
      double* row = joint.data() + (m * nu + v) * nc;
      for (std::size_t c = 0; c < nc; ++c) {
        double l = log_prior[c];
        for (int i = 0; i < counts.num_items(); ++i)
          for (int j = 0; j < counts.num_items(); ++j) {
            if (i == j) continue;
            const int n = counts.preferred(static_cast<int>(m), i, j);  // i preferred to j, n times
            if (n > 0) l += n * log_sigmoid(candidates[c] * (u(static_cast<Eigen::Index>(v), i) - u(static_cast<Eigen::Index>(v), j)));
          }
        row[c] = l;
      }
      log_z[m * nu + v] = log_sum_exp(std::span<const double>(row, nc));
    }
  RationalityPosterior post;
  post.candidates = candidates;
  std::vector<double> log_post(nc);
  std::vector<double> terms(nu), base(nu);
  for (std::size_t m = 0; m < teachers; ++m) {
    // log p(u) and the other teachers' evidence, which do not depend on teacher m's candidate.
    for (std::size_t v = 0; v < nu; ++v) {
      base[v] = std::log(utility_prior[v]);
      for (std::size_t k = 0; k < teachers; ++k)
        if (k != m) base[v] += log_z[k * nu + v];
    }
    for (std::size_t c = 0; c < nc; ++c) {
      for (std::size_t v = 0; v < nu; ++v) terms[v] = base[v] + joint[(m * nu + v) * nc + c];
      log_post[c] = log_sum_exp(terms);
    }
    const double total = log_sum_exp(log_post);
    std::vector<double> p(nc);
    double mean = 0.0;
    std::size_t mode = 0;
    for (std::size_t c = 0; c < nc; ++c) {
      p[c] = std::exp(log_post[c] - total);
      mean += p[c] * candidates[c];
      if (p[c] > p[mode]) mode = c;
    }
    post.probability.push_back(std::move(p));
    post.mean.push_back(mean);
    post.mode.push_back(candidates[mode]);
  }
  return post;
}

}  // namespace hublab
