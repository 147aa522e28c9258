#include "belief/product_belief.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <stdexcept>

#include "belief/gauss_legendre.h"

namespace hublab {
namespace {

// Normalises `w` in place; false (and `w` untouched) if its sum is not positive.
bool normalise(Eigen::VectorXd& w) {
  const double total = w.sum();
  if (!(total > 0.0) || !std::isfinite(total)) return false;
  w /= total;
  return true;
}

double entropy_of(const Eigen::VectorXd& w) {
  double h = 0.0;
  for (Eigen::Index i = 0; i < w.size(); ++i)
    if (w[i] > 0.0) h -= w[i] * std::log(w[i]);
  return h;
}

Eigen::Index argmax(const Eigen::VectorXd& w) {
  Eigen::Index best = 0;
  for (Eigen::Index i = 1; i < w.size(); ++i)
    if (w[i] > w[best]) best = i;
  return best;
}

Eigen::VectorXd prior_factor(const std::vector<double>& weights, Eigen::Index size) {
  Eigen::VectorXd w = weights.empty() ? Eigen::VectorXd::Ones(size)
                                      : Eigen::Map<const Eigen::VectorXd>(weights.data(), size).eval();
  return w / w.sum();
}

}  // namespace

ProductBelief::ProductBelief(const HubModel& model) : model_(&model) {
  const auto& grid = model.grid();
  const auto& prior = model.scenario().prior;
  const auto nu = static_cast<Eigen::Index>(grid.num_utility_vectors());
  utility_ = Eigen::VectorXd::Ones(nu);
  // Each factor normalised before the product: weights of 1e200 per item would overflow it.
  if (!prior.utility.empty())
    for (int i = 0; i < grid.num_items(); ++i) {
      const Eigen::VectorXd w = prior_factor(prior.utility[static_cast<std::size_t>(i)], static_cast<Eigen::Index>(prior.utility[static_cast<std::size_t>(i)].size()));
      for (Eigen::Index v = 0; v < nu; ++v) utility_[v] *= w[grid.level_of(static_cast<std::size_t>(v), i)];
    }
  // Unknown betas: each teacher's prior over its candidates, independent of the utilities.
  const auto& teachers = model.scenario().teachers;
  for (int m = 0; m < model.num_teachers(); ++m) {
    const auto& beta_prior = teachers[static_cast<std::size_t>(m)].beta_prior;
    if (!teachers[static_cast<std::size_t>(m)].beta_unknown() || beta_prior.empty()) continue;
    const Eigen::VectorXd w = prior_factor(beta_prior, static_cast<Eigen::Index>(beta_prior.size()));
    for (Eigen::Index v = 0; v < nu; ++v) utility_[v] *= w[grid.beta_level_of(static_cast<std::size_t>(v), m)];
  }
  // Beta profiles the prior rules out (scenario.h, BetaProfiles): profile b is
  // the hypotheses b * V .. b * V + V - 1, V the plain utility vectors.
  if (model.scenario().prior.betas != BetaProfiles::Independent) {
    const std::size_t plain = grid.num_plain_utility_vectors();
    std::vector<double> betas(static_cast<std::size_t>(model.num_teachers()));
    for (std::size_t b = 0; b < grid.num_beta_profiles(); ++b) {
      for (int m = 0; m < model.num_teachers(); ++m) betas[static_cast<std::size_t>(m)] = grid.teacher_beta(b * plain, m);
      if (!beta_profile_allowed(model.scenario().prior.betas, betas))
        utility_.segment(static_cast<Eigen::Index>(b * plain), static_cast<Eigen::Index>(plain)).setZero();
    }
  }
  utility_ /= utility_.sum();
  const auto nd = static_cast<Eigen::Index>(grid.num_distributions());
  for (int k = 0; k < grid.num_arms(); ++k)
    arms_.push_back(prior_factor(prior.arms.empty() ? std::vector<double>{} : prior.arms[static_cast<std::size_t>(k)], nd));
  scratch_.resize(nu);
}

void ProductBelief::update(int action, const Observation& obs) {
  if (model_->is_arm(action)) update_arm(action, obs.item);
  else update_preference(obs.teacher, obs.pair, obs.label);
}

void ProductBelief::update_arm(int arm, int item) {
  const auto& grid = model_->grid();
  if (arm < 0 || arm >= grid.num_arms() || item < 0 || item >= grid.num_items())
    throw std::out_of_range("ProductBelief::update_arm: arm or item out of range");
  Eigen::VectorXd next = arms_[static_cast<std::size_t>(arm)].cwiseProduct(grid.distributions().col(item));
  if (!normalise(next)) throw std::domain_error("observation has probability zero under the belief");
  arms_[static_cast<std::size_t>(arm)] = std::move(next);
}

void ProductBelief::update_preference(int teacher, int pair, int label) {
  const auto& sc = model_->scenario();
  if (teacher < 0 || teacher >= sc.num_teachers() || pair < 0 || pair >= static_cast<int>(sc.query_profile.size()) ||
      (label != 0 && label != 1))
    throw std::out_of_range("ProductBelief::update_preference: teacher, pair or label out of range");
  const auto& q = sc.query_profile[static_cast<std::size_t>(pair)];
  const AnswerTable& answers = model_->answers();
  for (Eigen::Index v = 0; v < utility_.size(); ++v)
    scratch_[v] = utility_[v] * answers.probability(static_cast<std::size_t>(v), teacher, q.first, q.second, label);
  if (!normalise(scratch_)) throw std::domain_error("observation has probability zero under the belief");
  utility_.swap(scratch_);
}

Eigen::VectorXd ProductBelief::item_marginal(int item) const {
  const auto& grid = model_->grid();
  Eigen::VectorXd m = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(grid.levels(item).size()));
  for (Eigen::Index v = 0; v < utility_.size(); ++v) m[grid.level_of(static_cast<std::size_t>(v), item)] += utility_[v];
  return m;
}

Eigen::VectorXd ProductBelief::beta_marginal(int teacher) const {
  const auto& grid = model_->grid();
  const std::size_t levels = grid.beta_values(teacher).size(), stride = grid.beta_stride(teacher);
  Eigen::VectorXd m = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(levels));
  // Hypotheses in index order, each added to its candidate's sum (the same order as one loop over v, without a
  // division per hypothesis): runs of `stride` share a candidate, `levels` runs a block.
  const double* w = utility_.data();
  const auto n = static_cast<std::size_t>(utility_.size());
  for (std::size_t block = 0; block < n; block += stride * levels)
    for (std::size_t l = 0; l < levels; ++l) {
      const double* run = w + block + l * stride;
      for (std::size_t r = 0; r < stride; ++r) m[static_cast<Eigen::Index>(l)] += run[r];
    }
  return m;
}

double ProductBelief::mean_beta(int teacher) const {
  const auto& values = model_->grid().beta_values(teacher);
  if (values.size() == 1) return values[0];  // a known beta: exactly (its marginal sums the weights, about 1)
  return beta_marginal(teacher).dot(Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size())));
}

Eigen::VectorXd ProductBelief::mean_utility() const { return model_->grid().utilities().transpose() * utility_; }

Eigen::VectorXd ProductBelief::mean_distribution(int arm) const {
  return model_->grid().distributions().transpose() * arms_[static_cast<std::size_t>(arm)];
}

double ProductBelief::arm_value_mean(int arm) const { return mean_utility().dot(mean_distribution(arm)); }

Eigen::VectorXd ProductBelief::arm_value_means() const {
  const Eigen::VectorXd mu = mean_utility();
  Eigen::VectorXd out(model_->grid().num_arms());
  for (int k = 0; k < model_->grid().num_arms(); ++k) out[k] = mu.dot(mean_distribution(k));
  return out;
}

int ProductBelief::best_arm() const {
  const Eigen::VectorXd v = arm_value_means();
  return static_cast<int>(argmax(v));
}

namespace {

// sum_r w_r x_r x_r^T over the rows x_r of `x`, in blocks of rows: diag(w) x in
// one go would be a temporary copy of the whole table (the grid's utility or
// distribution table, the largest things in memory).
Eigen::MatrixXd weighted_gram(const Eigen::MatrixXd& x, const Eigen::VectorXd& w) {
  constexpr Eigen::Index kBlock = 4096;
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(x.cols(), x.cols());
  for (Eigen::Index r = 0; r < x.rows(); r += kBlock) {
    const Eigen::Index len = std::min(kBlock, x.rows() - r);
    gram.noalias() += x.middleRows(r, len).transpose() * (w.segment(r, len).asDiagonal() * x.middleRows(r, len));
  }
  return gram;
}

}  // namespace

Eigen::MatrixXd ProductBelief::utility_second_moment() const { return weighted_gram(model_->grid().utilities(), utility_); }

double ProductBelief::arm_value_sd(int arm) const { return arm_value_sd(arm, utility_second_moment()); }

double ProductBelief::arm_value_sd(int arm, const Eigen::MatrixXd& utility_second_moment) const {
  const Eigen::MatrixXd md = weighted_gram(model_->grid().distributions(), arms_[static_cast<std::size_t>(arm)]);
  const double second = utility_second_moment.cwiseProduct(md).sum();
  const double mean = arm_value_mean(arm);
  return std::sqrt(std::max(0.0, second - mean * mean));
}

namespace {

// The sweep of best_arm_probabilities for one utility vector at a time, with
// its scratch. Under one vector the arms' values are independent draws from
// the candidates' values, each arm by its own weights: going up the sorted
// values, `below` holds each arm's chance of a value under the current group,
// and an arm is best at the group's value with the chance that it takes it,
// every other arm is below it or ties, shared among the ties.
class BestArmSweep {
 public:
  explicit BestArmSweep(const std::vector<Eigen::VectorXd>& arms, std::size_t distributions) : arms_(arms.size()) {
    weights_.resize(static_cast<Eigen::Index>(distributions), static_cast<Eigen::Index>(arms_));
    for (std::size_t k = 0; k < arms_; ++k) weights_.col(static_cast<Eigen::Index>(k)) = arms[k];
    below_.resize(arms_);
    equal_.resize(arms_);
    rules_.resize((arms_ + 1) / 2 + 1);
    prefix_.resize(arms_ * ((arms_ + 1) / 2));
    running_.resize((arms_ + 1) / 2);
  }

  // Adds `weight` times each arm's chance of being best under one utility
  // vector, given its distributions in ascending value (`order`) cut into
  // tie groups of `sizes`, to `out`.
  template <class Index, class Size>
  void add(std::span<const Index> order, std::span<const Size> sizes, double weight, Eigen::VectorXd& out) {
    std::fill(below_.begin(), below_.end(), 0.0);
    std::size_t g = 0;
    for (const Size size : sizes) {
      const std::size_t end = g + size;
      // A group of one distribution (the usual case) takes its row as it is: 0 + x is x.
      const double* first = weights_.row(static_cast<Eigen::Index>(order[g])).data();
      std::copy_n(first, arms_, equal_.begin());
      for (std::size_t i = g + 1; i < end; ++i) {
        const double* row = weights_.row(static_cast<Eigen::Index>(order[i])).data();
        for (std::size_t k = 0; k < arms_; ++k) equal_[k] += row[k];
      }
      add_group(weight, out);
      for (std::size_t k = 0; k < arms_; ++k) below_[k] += equal_[k];
      g = end;
    }
  }

 private:
  // With l_j = below_j, e_j = equal_j and f_j(x) = l_j + e_j x, the chance
  // that i other arms tie arm k at this value and the rest are below it is
  // the coefficient of x^i in q_k(x) = prod_{j != k} f_j(x), and arm k's
  // share, E[1 / (1 + ties)] = sum_i q_i / (i + 1), is the integral of q_k
  // over [0, 1]. q_k has degree below the count of active arms (e_j > 0), so
  // a Gauss-Legendre rule of half that many nodes integrates it exactly; at
  // each node the products of all other arms' factors come from prefix and
  // suffix products: K x m products a group, no division.
  void add_group(double weight, Eigen::VectorXd& out) {
    // An arm is active when it can take the group's value (equal > 0). Only
    // active arms gain, and an inactive arm that cannot be below the value
    // either leaves no chance of any arm being best here.
    std::size_t active = 0;
    bool blocked = false;
    for (std::size_t k = 0; k < arms_; ++k) {  // without a branch per arm
      blocked |= equal_[k] == 0.0 && below_[k] == 0.0;
      active += equal_[k] != 0.0;
    }
    if (blocked || active == 0) return;
    const GaussLegendreRule& rule = rule_of((active + 1) / 2);
    // The common rules (up to 8 active arms) with their node count fixed, so that the loops over nodes unroll.
    switch (rule.nodes.size()) {
      case 1: return integrate<1>(rule, weight, out);
      case 2: return integrate<2>(rule, weight, out);
      case 3: return integrate<3>(rule, weight, out);
      case 4: return integrate<4>(rule, weight, out);
      default: return integrate<0>(rule, weight, out);
    }
  }

  // add_group's integration with the rule's M nodes (0: as many as it has).
  template <std::size_t M>
  void integrate(const GaussLegendreRule& rule, double weight, Eigen::VectorXd& out) {
    const std::size_t m = M > 0 ? M : rule.nodes.size();
    const double* t = rule.nodes.data();
    double local[M > 0 ? M : 1];  // in registers when M is fixed
    double* running = M > 0 ? local : running_.data();
    for (std::size_t n = 0; n < m; ++n) running[n] = 1.0;
    for (std::size_t k = 0; k < arms_; ++k) {  // prefix_[k][n] = prod_{j < k} f_j(t_n)
      double* pre = prefix_.data() + k * m;
      const double l = below_[k], e = equal_[k];
      for (std::size_t n = 0; n < m; ++n) {
        pre[n] = running[n];
        running[n] *= l + e * t[n];
      }
    }
    for (std::size_t n = 0; n < m; ++n) running[n] = rule.weights[n];  // weight_n prod_{j > k} f_j(t_n), from the top
    for (std::size_t k = arms_; k-- > 0;) {
      const double l = below_[k], e = equal_[k];
      if (e != 0.0) {
        const double* pre = prefix_.data() + k * m;
        double share = 0.0;
        for (std::size_t n = 0; n < m; ++n) share += pre[n] * running[n];
        out[static_cast<Eigen::Index>(k)] += weight * e * share;
      }
      for (std::size_t n = 0; n < m; ++n) running[n] *= l + e * t[n];
    }
  }

  const GaussLegendreRule& rule_of(std::size_t m) {
    if (rules_[m].nodes.empty()) rules_[m] = gauss_legendre_rule(m);
    return rules_[m];
  }

  std::size_t arms_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> weights_;  // [distribution][arm]
  std::vector<double> below_, equal_;
  std::vector<double> prefix_, running_;   // [arm][node], [node]
  std::vector<GaussLegendreRule> rules_;   // [m]: computed when first needed
};

// The weights of the utility vectors: the hypotheses' own, or with hidden betas those that share a vector
// summed (into `summed`, which the result then refers to).
const Eigen::VectorXd& plain_weights_of(const ProductBelief& belief, Eigen::VectorXd& summed) {
  if (!belief.model().grid().has_unknown_betas()) return belief.utility_weights();
  summed = belief.plain_utility_weights();
  return summed;
}

// Calls visit(plain, order, sizes, weight) for every utility vector `plain`
// in [begin, end) of positive weight in `w` (plain_weights_of): its
// distributions in ascending value and its tie groups' sizes, from `kept` or
// sorted here (the same result).
template <class Visit>
void for_each_tie_ordered(const HypothesisGrid& grid, const Eigen::VectorXd& w, Eigen::Index begin, Eigen::Index end, const ValueOrder* kept,
                          Visit&& visit) {
  Eigen::VectorXd values;
  std::vector<std::uint32_t> order, sizes;
  for (Eigen::Index p = begin; p < end; ++p) {
    if (w[p] == 0.0) continue;
    const auto plain = static_cast<std::size_t>(p);
    if (kept) {
      visit(plain, kept->order(plain), kept->group_sizes(plain), w[p]);
    } else {
      sort_into_tie_groups(grid, plain, values, order, sizes);
      visit(plain, std::span<const std::uint32_t>(order), std::span<const std::uint32_t>(sizes), w[p]);
    }
  }
}

}  // namespace

Eigen::VectorXd ProductBelief::plain_utility_weights() const {
  const std::size_t plain = model_->grid().num_plain_utility_vectors();
  Eigen::VectorXd w = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(plain));
  for (Eigen::Index h = 0; h < utility_.size(); ++h) w[static_cast<Eigen::Index>(static_cast<std::size_t>(h) % plain)] += utility_[h];
  return w;
}

Eigen::VectorXd ProductBelief::best_arm_probabilities(const ValueOrder* order, const ParallelFor& parallel) const {
  const HypothesisGrid& grid = model_->grid();
  Eigen::VectorXd summed;
  const Eigen::VectorXd& w = plain_weights_of(*this, summed);
  const auto vectors = static_cast<std::size_t>(w.size());
  const std::size_t pieces = (vectors + kBestArmPiece - 1) / kBestArmPiece;
  std::vector<Eigen::VectorXd> sums(pieces, Eigen::VectorXd::Zero(grid.num_arms()));
  run_pieces(parallel, pieces, [&](std::size_t piece) {
    BestArmSweep sweep(arms_, grid.num_distributions());
    const auto begin = static_cast<Eigen::Index>(piece * kBestArmPiece);
    const auto end = static_cast<Eigen::Index>(std::min(vectors, (piece + 1) * kBestArmPiece));
    for_each_tie_ordered(grid, w, begin, end, order, [&](std::size_t, auto sorted, auto sizes, double weight) { sweep.add(sorted, sizes, weight, sums[piece]); });
  });
  Eigen::VectorXd out = Eigen::VectorXd::Zero(grid.num_arms());
  for (const auto& s : sums) out += s;
  return out;
}

double ProductBelief::expected_best_value(const ValueOrder* order) const {
  const HypothesisGrid& grid = model_->grid();
  std::vector<double> below(static_cast<std::size_t>(grid.num_arms()));
  double total = 0.0;
  Eigen::VectorXd summed;
  const Eigen::VectorXd& w = plain_weights_of(*this, summed);
  for_each_tie_ordered(grid, w, 0, w.size(), order, [&](std::size_t plain, auto sorted, auto sizes, double weight) {
    std::fill(below.begin(), below.end(), 0.0);
    const auto u = grid.utilities().row(static_cast<Eigen::Index>(plain));
    double cdf_before = 0.0, mean = 0.0;  // P(max <= the last group's value), and E[max] so far
    std::size_t g = 0;
    for (const auto size : sizes) {
      for (std::size_t i = g; i < g + size; ++i)
        for (std::size_t k = 0; k < below.size(); ++k) below[k] += arms_[k][static_cast<Eigen::Index>(sorted[i])];
      double cdf = 1.0;
      for (double b : below) cdf *= b;
      mean += grid.distributions().row(static_cast<Eigen::Index>(sorted[g])).dot(u) * (cdf - cdf_before);
      cdf_before = cdf;
      g += size;
    }
    total += weight * mean;
  });
  return total;
}

double ProductBelief::probability(const HubState& s) const {
  double p = utility_[s.utility];
  for (std::size_t k = 0; k < arms_.size(); ++k) p *= arms_[k][s.arms[k]];
  return p;
}

HubState ProductBelief::map_state() const {
  HubState s;
  s.utility = static_cast<std::uint32_t>(argmax(utility_));
  for (const auto& w : arms_) s.arms.push_back(static_cast<std::uint32_t>(argmax(w)));
  return s;
}

HubState ProductBelief::sample(Rng& rng) const {
  HubState s;
  s.utility = static_cast<std::uint32_t>(rng.categorical(std::span<const double>(utility_.data(), static_cast<std::size_t>(utility_.size()))));
  for (const auto& w : arms_) {
    const auto d = rng.categorical(std::span<const double>(w.data(), static_cast<std::size_t>(w.size())));
    s.arms.push_back(static_cast<std::uint32_t>(d));
  }
  return s;
}

double ProductBelief::utility_entropy() const { return entropy_of(utility_); }
double ProductBelief::arm_entropy(int arm) const { return entropy_of(arms_[static_cast<std::size_t>(arm)]); }

double ProductBelief::entropy() const {
  double h = utility_entropy();
  for (int k = 0; k < static_cast<int>(arms_.size()); ++k) h += arm_entropy(k);
  return h;
}

}  // namespace hublab
