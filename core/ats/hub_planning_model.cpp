#include "ats/hub_planning_model.h"

#include <algorithm>
#include <span>
#include <stdexcept>

namespace hublab {
namespace {

// Arm values are tabulated for every (utility vector, distribution) pair up to this many pairs.
constexpr double kValueTableLimit = 1 << 20;

}  // namespace

HubPlanningModel::HubPlanningModel(const HubModel& model, double planning_discount)
    : model_(model), discount_(planning_discount), arms_(model.num_arms()), items_(model.grid().num_items()),
      pairs_(static_cast<int>(model.scenario().query_profile.size())) {
  double c = 0.0;
  for (int q = 0; q < pairs_; ++q) pair_cdf_.push_back(c += model.query_pair_probability(q));
  const auto& d = model.grid().distributions();
  dist_cdf_.reserve(static_cast<std::size_t>(d.rows()) * static_cast<std::size_t>(items_));
  for (Eigen::Index r = 0; r < d.rows(); ++r) {
    double acc = 0.0;
    for (int i = 0; i < items_; ++i) dist_cdf_.push_back(acc += d(r, i));
  }
  // Arm values of every (utility vector, distribution) pair, unless the table
  // would be large (then they are computed per particle).
  const auto& u = model.grid().utilities();
  if (static_cast<double>(u.rows()) * static_cast<double>(d.rows()) <= kValueTableLimit) {
    const Eigen::MatrixXd table = u * d.transpose();
    value_table_.resize(static_cast<std::size_t>(table.size()));
    for (Eigen::Index v = 0; v < table.rows(); ++v)
      for (Eigen::Index r = 0; r < table.cols(); ++r) value_table_[static_cast<std::size_t>(v * table.cols() + r)] = table(v, r);
  }
}

double HubPlanningModel::memory_bytes(const GridCounts& g, double particles) {
  const double table = g.utility_vectors * g.distributions;
  // The cumulative tables (pairs; items per distribution; the root's factors),
  // the value table and, while it is built, Eigen's copy of it; then each
  // particle's utility index, distributions, values and best arm, in vectors
  // that grow by doubling.
  return 8.0 * (2.0 * g.pairs + g.distributions * g.items + g.utility_vectors + g.arms * g.distributions) +
         (table <= kValueTableLimit ? 16.0 * table : 0.0) + 2.0 * particles * (4.0 + 12.0 * g.arms + 4.0);
}

void HubPlanningModel::set_root_belief(const ProductBelief& belief) {
  const auto span_of = [](const Eigen::VectorXd& w) { return std::span<const double>(w.data(), static_cast<std::size_t>(w.size())); };
  root_utility_cdf_.clear();
  root_utility_cdf_.reserve(static_cast<std::size_t>(belief.utility_weights().size()));
  append_running_sum(span_of(belief.utility_weights()), root_utility_cdf_);
  root_arm_cdf_.clear();
  root_arm_cdf_.reserve(static_cast<std::size_t>(arms_) * static_cast<std::size_t>(belief.arm_weights(0).size()));
  for (int k = 0; k < arms_; ++k) append_running_sum(span_of(belief.arm_weights(k)), root_arm_cdf_);
}

HubPlanningModel::State HubPlanningModel::sample_particle(Rng& rng) {
  if (root_utility_cdf_.empty()) throw std::logic_error("HubPlanningModel: set_root_belief first");
  const auto utility = static_cast<std::uint32_t>(sample_cdf(root_utility_cdf_, 0, root_utility_cdf_.size(), rng));
  const std::size_t nd = model_.grid().num_distributions();
  scratch_arms_.resize(static_cast<std::size_t>(arms_));
  for (int k = 0; k < arms_; ++k)
    scratch_arms_[static_cast<std::size_t>(k)] = static_cast<std::uint32_t>(sample_cdf(root_arm_cdf_, static_cast<std::size_t>(k) * nd, nd, rng));
  return add_particle(utility, scratch_arms_.data());
}

HubPlanningModel::State HubPlanningModel::add_particle(std::uint32_t utility, const std::uint32_t* arms) {
  const auto id = static_cast<State>(utility_.size());
  utility_.push_back(utility);
  const std::size_t nd = model_.grid().num_distributions();
  const auto& u = model_.grid().utilities();
  const auto& d = model_.grid().distributions();
  int best = 0;
  for (int k = 0; k < arms_; ++k) {
    const std::uint32_t dist = arms[k];
    arm_dist_.push_back(dist);
    values_.push_back(value_table_.empty() ? u.row(utility).dot(d.row(dist)) : value_table_[utility * nd + dist]);
    if (values_.back() > values_[id * static_cast<std::size_t>(arms_) + static_cast<std::size_t>(best)]) best = k;
  }
  best_.push_back(best);
  return id;
}

void HubPlanningModel::clear_particles() {
  utility_.clear();
  arm_dist_.clear();
  values_.clear();
  best_.clear();
}

HubState HubPlanningModel::state(State s) const {
  HubState h;
  h.utility = utility_[s];
  for (int k = 0; k < arms_; ++k) h.arms.push_back(arm_dist_[s * static_cast<std::size_t>(arms_) + static_cast<std::size_t>(k)]);
  return h;
}

HubPlanningModel::Observation HubPlanningModel::encode(const hublab::Observation& o) const {
  if (!o.is_query()) return o.item;
  return (o.teacher * pairs_ + o.pair) * 2 + o.label;
}

hublab::Observation HubPlanningModel::decode(int action, Observation code) const {
  hublab::Observation o;
  if (model_.is_arm(action)) {
    o.item = code;
    return o;
  }
  o.label = code % 2;
  o.pair = (code / 2) % pairs_;
  o.teacher = (code / 2) / pairs_;
  return o;
}

}  // namespace hublab
