#include "belief/particle_belief.h"

#include <algorithm>
#include <stdexcept>

#include "belief/product_belief.h"
#include "random/cumulative_draw.h"
#include "random/guided_cumulative.h"

namespace hublab {
namespace {

// The cumulative table of a weight vector, for draw_cumulative.
std::vector<double> cumulative(const Eigen::VectorXd& w) {
  std::vector<double> c;
  c.reserve(static_cast<std::size_t>(w.size()));
  append_running_sum(std::span<const double>(w.data(), static_cast<std::size_t>(w.size())), c);
  return c;
}

}  // namespace

ParticleBelief::ParticleBelief(const HubModel& model, int particles, std::uint64_t seed)
    : model_(model), arms_per_state_(model.num_arms()), rng_(seed) {
  if (particles < 1) throw std::invalid_argument("ParticleBelief: needs at least one particle");
  const ProductBelief prior(model);
  const std::vector<double> u = cumulative(prior.utility_weights());
  std::vector<std::vector<double>> d;
  for (int k = 0; k < arms_per_state_; ++k) d.push_back(cumulative(prior.arm_weights(k)));
  const auto n = static_cast<std::size_t>(particles);
  utility_.resize(n);
  arms_.resize(n * static_cast<std::size_t>(arms_per_state_));
  for (std::size_t i = 0; i < n; ++i) {
    utility_[i] = static_cast<std::uint32_t>(draw_cumulative(u.data(), u.size(), rng_));
    for (int k = 0; k < arms_per_state_; ++k) {
      const auto& c = d[static_cast<std::size_t>(k)];
      arms_[i * static_cast<std::size_t>(arms_per_state_) + static_cast<std::size_t>(k)] =
          static_cast<std::uint32_t>(draw_cumulative(c.data(), c.size(), rng_));
    }
  }
  // Number the distinct states once: sort the particles by state (utility, then arms) and count the runs.
  const std::size_t k = static_cast<std::size_t>(arms_per_state_);
  const auto less = [&](std::size_t a, std::size_t b) {
    if (utility_[a] != utility_[b]) return utility_[a] < utility_[b];
    return std::lexicographical_compare(arms(a), arms(a) + k, arms(b), arms(b) + k);
  };
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), less);
  state_id_.resize(n);
  for (std::size_t r = 0; r < n; ++r) {
    if (r > 0 && less(order[r - 1], order[r])) ++prior_states_;
    state_id_[order[r]] = prior_states_;
  }
  ++prior_states_;
}

void ParticleBelief::likelihoods(int action, const Observation& obs) {
  // The state-independent factors (the pair's and the teacher's probability)
  // cancel in the resampling. A likelihood depends on one index of the state
  // (the pulled arm's distribution, or the utility hypothesis): each value is
  // computed once per step and looked up per particle.
  const auto& grid = model_.grid();
  const std::size_t n = utility_.size(), k = static_cast<std::size_t>(arms_per_state_);
  by_index_.clear();
  likelihoods_.resize(n);
  if (model_.is_arm(action)) {
    for (std::size_t d = 0; d < grid.num_distributions(); ++d)
      by_index_.push_back(grid.distributions()(static_cast<Eigen::Index>(d), obs.item));
    for (std::size_t i = 0; i < n; ++i) likelihoods_[i] = by_index_[arms_[i * k + static_cast<std::size_t>(action)]];
    return;
  }
  const QueryPair& q = model_.scenario().query_profile[static_cast<std::size_t>(obs.pair)];
  for (std::size_t h = 0; h < grid.num_utility_vectors(); ++h)
    by_index_.push_back(model_.answers().original_code_probability(h, obs.teacher, q.first, q.second, obs.label));
  for (std::size_t i = 0; i < n; ++i) likelihoods_[i] = by_index_[utility_[i]];
}

void ParticleBelief::update(int action, const Observation& obs) {
  const std::size_t n = utility_.size(), k = static_cast<std::size_t>(arms_per_state_);
  likelihoods(action, obs);
  // As many draws as particles from one table: a guided one finds each in
  // about one probe, with draw_cumulative's index for the same uniform draw.
  table_.assign(likelihoods_);
  if (!(table_.cdf().back() > 0.0)) {
    ++collapses_;
    return;
  }
  next_utility_.resize(n);
  next_arms_.resize(n * k);
  next_state_id_.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t i = table_.draw(rng_);
    next_utility_[j] = utility_[i];
    next_state_id_[j] = state_id_[i];
    // A few indices: a loop, not a call to memmove per particle.
    for (std::size_t c = 0; c < k; ++c) next_arms_[j * k + c] = arms_[i * k + c];
  }
  utility_.swap(next_utility_);
  arms_.swap(next_arms_);
  state_id_.swap(next_state_id_);
}

std::size_t ParticleBelief::distinct_states() const {
  std::vector<char> seen(prior_states_, 0);
  std::size_t count = 0;
  for (const std::uint32_t id : state_id_) {
    count += seen[id] == 0;
    seen[id] = 1;
  }
  return count;
}

}  // namespace hublab
