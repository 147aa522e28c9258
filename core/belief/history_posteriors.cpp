#include "belief/history_posteriors.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hublab {
namespace {

// About 1 MiB of posteriors per chunk (at least one slot).
constexpr std::size_t kChunkDoubles = std::size_t(1) << 17;

}  // namespace

HistoryPosteriors::HistoryPosteriors(const HubModel& model)
    : model_(model), nu_(model.grid().num_utility_vectors()), nd_(model.grid().num_distributions()),
      items_(model.grid().num_items()), arms_(model.num_arms()) {
  // Per slot: the utility weights, each arm's weights, then the derived
  // E[u] (N), E[d_k] (K x N) and the arm values E[u . d_k] (K), so that an
  // update recomputes only what its factor changes.
  const auto n = static_cast<std::size_t>(items_), k = static_cast<std::size_t>(arms_);
  mean_u_offset_ = nu_ + k * nd_;
  mean_d_offset_ = mean_u_offset_ + n;
  values_offset_ = mean_d_offset_ + k * n;
  stride_ = values_offset_ + k;
  nodes_per_chunk_ = std::max<std::size_t>(1, kChunkDoubles / stride_);
  const auto& u = model.grid().utilities();
  const auto& sc = model.scenario();
  answer_likelihood_.reserve(sc.teachers.size() * n * n * nu_);
  item_likelihood_.reserve(n * nd_);
  for (const auto& t : sc.teachers)
    for (int w = 0; w < items_; ++w)
      for (int l = 0; l < items_; ++l)
        for (std::size_t v = 0; v < nu_; ++v)
          answer_likelihood_.push_back(sigmoid(t.beta * (u(static_cast<Eigen::Index>(v), w) - u(static_cast<Eigen::Index>(v), l))));
  const auto& d = model.grid().distributions();
  for (int i = 0; i < items_; ++i)
    for (std::size_t r = 0; r < nd_; ++r) item_likelihood_.push_back(d(static_cast<Eigen::Index>(r), i));
}

double HistoryPosteriors::memory_bytes(const GridCounts& g, double nodes) {
  const double nu = g.utility_vectors, nd = g.distributions, n = g.items, k = g.arms, m = g.teachers;
  const double stride = nu + k * nd + (k + 1.0) * n + k;
  const double per_chunk = std::max(1.0, std::floor(static_cast<double>(kChunkDoubles) / stride));
  const double slots = std::ceil(std::max(nodes, 1.0) / per_chunk) * per_chunk;
  // The slots with their flags, greedy values and arms (vectors that grow by
  // doubling: up to twice their size), and the two likelihood tables.
  return 8.0 * (slots * stride + m * n * n * nu + n * nd) + 2.0 * slots * (1.0 + 8.0 + 4.0);
}

void HistoryPosteriors::ensure(int node) {
  const auto n = static_cast<std::size_t>(node) + 1;
  if (known_.size() < n) {
    known_.resize(n, 0);
    greedy_value_.resize(n, 0.0);
    greedy_arm_.resize(n, 0);
    // Uninitialised: pages are only touched as slots are written.
    while (chunks_.size() * nodes_per_chunk_ < n) chunks_.emplace_back(new double[nodes_per_chunk_ * stride_]);
  }
}

void HistoryPosteriors::reset(int root, const ProductBelief& belief) {
  std::fill(known_.begin(), known_.end(), 0);
  ensure(root);
  double* b = block(root);
  for (std::size_t v = 0; v < nu_; ++v) b[v] = belief.utility_weights()[static_cast<Eigen::Index>(v)];
  for (int k = 0; k < arms_; ++k)
    for (std::size_t r = 0; r < nd_; ++r) b[nu_ + static_cast<std::size_t>(k) * nd_ + r] = belief.arm_weights(k)[static_cast<Eigen::Index>(r)];
  known_[static_cast<std::size_t>(root)] = 1;
  update_mean_utility(root);
  for (int k = 0; k < arms_; ++k) update_mean_distribution(root, k);
  evaluate(root);
}

void HistoryPosteriors::set_root(int root) {
  if (!has(root)) throw std::logic_error("HistoryPosteriors: the new root has no posterior");
}

double HistoryPosteriors::derive(int node, int parent, int action, const Observation& o) {
  const double p = try_derive(node, parent, action, o);
  if (!(p > 0.0)) throw std::domain_error("HistoryPosteriors: impossible observation");
  return p;
}

double HistoryPosteriors::try_derive(int node, int parent, int action, const Observation& o) {
  if (!has(parent)) throw std::logic_error("HistoryPosteriors: parent posterior missing");
  ensure(node);
  const double* p = block(parent);
  double* b = block(node);
  std::copy(p, p + stride_, b);
  // The one factor the observation touches, and its likelihood.
  double* factor;
  const double* lik;
  std::size_t size;
  if (model_.is_arm(action)) {
    factor = b + nu_ + static_cast<std::size_t>(action) * nd_;
    lik = item_likelihood_.data() + static_cast<std::size_t>(o.item) * nd_;
    size = nd_;
  } else {
    const auto& q = model_.scenario().query_profile[static_cast<std::size_t>(o.pair)];
    const int winner = o.label == 1 ? q.second : q.first;
    const int loser = o.label == 1 ? q.first : q.second;
    factor = b;
    lik = answer_likelihood_.data() + ((static_cast<std::size_t>(o.teacher) * items_ + winner) * items_ + loser) * nu_;
    size = nu_;
  }
  double total = 0.0;
  for (std::size_t i = 0; i < size; ++i) total += (factor[i] *= lik[i]);
  if (!(total > 0.0)) {
    known_[static_cast<std::size_t>(node)] = 0;
    return 0.0;
  }
  // Divide, not multiply by 1 / total: an observation the parent all but
  // rules out can have total below 1 / DBL_MAX (a long episode concentrates an
  // arm's weights), and its inverse would be +inf, turning weights into
  // inf or NaN (0 * inf) and every value computed from them into NaN.
  for (std::size_t i = 0; i < size; ++i) factor[i] /= total;
  known_[static_cast<std::size_t>(node)] = 1;
  if (model_.is_arm(action)) update_mean_distribution(node, action);
  else update_mean_utility(node);
  evaluate(node);
  return total;
}

void HistoryPosteriors::update_mean_utility(int node) {
  double* b = block(node);
  const auto& u = model_.grid().utilities();
  for (int i = 0; i < items_; ++i) {
    const double* col = u.data() + static_cast<std::size_t>(i) * nu_;  // column-major: item i's column
    double m = 0.0;
    for (std::size_t v = 0; v < nu_; ++v) m += b[v] * col[v];
    b[mean_u_offset_ + static_cast<std::size_t>(i)] = m;
  }
}

void HistoryPosteriors::update_mean_distribution(int node, int arm) {
  double* b = block(node);
  const double* w = b + nu_ + static_cast<std::size_t>(arm) * nd_;
  double* mean = b + mean_d_offset_ + static_cast<std::size_t>(arm) * static_cast<std::size_t>(items_);
  const auto& d = model_.grid().distributions();
  for (int i = 0; i < items_; ++i) mean[i] = 0.0;
  for (std::size_t r = 0; r < nd_; ++r) {
    if (w[r] == 0.0) continue;
    for (int i = 0; i < items_; ++i) mean[i] += w[r] * d(static_cast<Eigen::Index>(r), i);
  }
}

void HistoryPosteriors::evaluate(int node) {
  double* b = block(node);
  const double* mean_u = b + mean_u_offset_;
  int best = 0;
  double best_value = 0.0;
  for (int k = 0; k < arms_; ++k) {
    const double* mean_d = b + mean_d_offset_ + static_cast<std::size_t>(k) * static_cast<std::size_t>(items_);
    double value = 0.0;
    for (int i = 0; i < items_; ++i) value += mean_u[i] * mean_d[i];  // E[u . d_k] = E[u] . E[d_k]: independent factors
    b[values_offset_ + static_cast<std::size_t>(k)] = value;
    if (k == 0 || value > best_value) {
      best = k;
      best_value = value;
    }
  }
  greedy_value_[static_cast<std::size_t>(node)] = best_value;
  greedy_arm_[static_cast<std::size_t>(node)] = best;
}

}  // namespace hublab
