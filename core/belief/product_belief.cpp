#include "belief/product_belief.h"

#include <algorithm>

#include <cmath>
#include <stdexcept>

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
  Eigen::VectorXd m = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(grid.beta_values(teacher).size()));
  for (Eigen::Index v = 0; v < utility_.size(); ++v) m[grid.beta_level_of(static_cast<std::size_t>(v), teacher)] += utility_[v];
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

double ProductBelief::arm_value_sd(int arm) const {
  const Eigen::MatrixXd md = weighted_gram(model_->grid().distributions(), arms_[static_cast<std::size_t>(arm)]);
  const double second = utility_second_moment().cwiseProduct(md).sum();
  const double mean = arm_value_mean(arm);
  return std::sqrt(std::max(0.0, second - mean * mean));
}

namespace {

// For each utility hypothesis u of positive weight: visit(u, values, order)
// with the candidate distributions' values under u and their order,
// ascending. Under one u the arms' values are independent draws from these
// values (each arm by its own weights): the sweeps below rest on that.
template <class Visit>
void for_each_sorted_values(const HypothesisGrid& grid, const Eigen::VectorXd& utility, Visit&& visit) {
  const auto nd = static_cast<Eigen::Index>(grid.num_distributions());
  std::vector<Eigen::Index> order(static_cast<std::size_t>(nd));
  Eigen::VectorXd values(nd);
  for (Eigen::Index u = 0; u < utility.size(); ++u) {
    if (utility[u] == 0.0) continue;
    values.noalias() = grid.distributions() * grid.utilities().row(u).transpose();
    for (Eigen::Index d = 0; d < nd; ++d) order[static_cast<std::size_t>(d)] = d;
    std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return values[a] < values[b]; });
    visit(u, values, order);
  }
}

}  // namespace

Eigen::VectorXd ProductBelief::best_arm_probabilities() const {
  const int k_arms = model_->grid().num_arms();
  Eigen::VectorXd out = Eigen::VectorXd::Zero(k_arms);
  std::vector<double> below(static_cast<std::size_t>(k_arms)), equal(static_cast<std::size_t>(k_arms));
  std::vector<double> poly(static_cast<std::size_t>(k_arms) + 1), quotient(static_cast<std::size_t>(k_arms));
  for_each_sorted_values(model_->grid(), utility_, [&](Eigen::Index u, const Eigen::VectorXd& values, const std::vector<Eigen::Index>& order) {
    std::fill(below.begin(), below.end(), 0.0);
    for (std::size_t g = 0; g < order.size();) {
      // One group of tied values: [g, end).
      std::size_t end = g + 1;
      const double v0 = values[order[g]];
      while (end < order.size() && values[order[end]] - v0 <= kValueTieTolerance * (1.0 + std::abs(v0))) ++end;
      for (int k = 0; k < k_arms; ++k) {
        double e = 0.0;
        for (std::size_t i = g; i < end; ++i) e += arms_[static_cast<std::size_t>(k)][order[i]];
        equal[static_cast<std::size_t>(k)] = e;
      }
      // poly(x) = prod_j (below_j + equal_j x): coefficient i is the chance
      // that i arms tie at this value and every other arm is below it.
      std::fill(poly.begin(), poly.end(), 0.0);
      poly[0] = 1.0;
      for (int j = 0; j < k_arms; ++j) {
        const double l = below[static_cast<std::size_t>(j)], e = equal[static_cast<std::size_t>(j)];
        for (int i = j + 1; i >= 1; --i) poly[static_cast<std::size_t>(i)] = poly[static_cast<std::size_t>(i)] * l + poly[static_cast<std::size_t>(i - 1)] * e;
        poly[0] *= l;
      }
      for (int k = 0; k < k_arms; ++k) {
        const double l = below[static_cast<std::size_t>(k)], e = equal[static_cast<std::size_t>(k)];
        if (e == 0.0) continue;
        // The others' polynomial, poly / (l + e x), divided in the stable direction.
        if (l >= e) {
          double carry = 0.0;
          for (int i = 0; i < k_arms; ++i) {
            quotient[static_cast<std::size_t>(i)] = (poly[static_cast<std::size_t>(i)] - e * carry) / l;
            carry = quotient[static_cast<std::size_t>(i)];
          }
        } else {
          double carry = 0.0;
          for (int i = k_arms; i >= 1; --i) {
            quotient[static_cast<std::size_t>(i - 1)] = (poly[static_cast<std::size_t>(i)] - l * carry) / e;
            carry = quotient[static_cast<std::size_t>(i - 1)];
          }
        }
        // E[1 / (1 + ties among the others)] = sum_i q_i / (i + 1).
        double share = 0.0;
        for (int i = 0; i < k_arms; ++i) share += quotient[static_cast<std::size_t>(i)] / (i + 1);
        out[k] += utility_[u] * e * share;
      }
      for (int k = 0; k < k_arms; ++k) below[static_cast<std::size_t>(k)] += equal[static_cast<std::size_t>(k)];
      g = end;
    }
  });
  return out;
}

double ProductBelief::expected_best_value() const {
  std::vector<double> below(static_cast<std::size_t>(model_->grid().num_arms()));
  double total = 0.0;
  for_each_sorted_values(model_->grid(), utility_, [&](Eigen::Index u, const Eigen::VectorXd& values, const std::vector<Eigen::Index>& order) {
    std::fill(below.begin(), below.end(), 0.0);
    double cdf_before = 0.0, mean = 0.0;  // P(max <= the last value passed), and E[max] so far
    for (Eigen::Index d : order) {
      for (std::size_t k = 0; k < below.size(); ++k) below[k] += arms_[k][d];
      double cdf = 1.0;
      for (double b : below) cdf *= b;
      mean += values[d] * (cdf - cdf_before);
      cdf_before = cdf;
    }
    total += utility_[u] * mean;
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
