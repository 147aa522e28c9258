#include "ats/hub_planning_model.h"

#include <algorithm>
#include <stdexcept>

namespace hublab {

HubPlanningModel::HubPlanningModel(const HubModel& model, double planning_discount)
    : model_(model), discount_(planning_discount), arms_(model.num_arms()), items_(model.grid().num_items()),
      pairs_(static_cast<int>(model.scenario().query_profile.size())) {
  double c = 0.0;
  for (int q = 0; q < pairs_; ++q) pair_cdf_.push_back(c += model.query_pair_probability(q));
  const auto& d = model.grid().distributions();
  for (Eigen::Index r = 0; r < d.rows(); ++r) {
    double acc = 0.0;
    for (int i = 0; i < items_; ++i) dist_cdf_.push_back(acc += d(r, i));
  }
}

std::size_t HubPlanningModel::sample_cdf(const std::vector<double>& cdf, std::size_t begin, std::size_t size, Rng& rng) const {
  const double target = rng.uniform() * cdf[begin + size - 1];
  const auto first = cdf.begin() + static_cast<std::ptrdiff_t>(begin);
  const auto it = std::upper_bound(first, first + static_cast<std::ptrdiff_t>(size), target);
  return std::min(static_cast<std::size_t>(it - first), size - 1);
}

planner::Transition<HubPlanningModel::State, HubPlanningModel::Observation> HubPlanningModel::generate(State s, int action, Rng& rng) const {
  if (model_.is_arm(action)) {
    const std::size_t dist = arm_dist_[s * static_cast<std::size_t>(arms_) + static_cast<std::size_t>(action)];
    const auto item = sample_cdf(dist_cdf_, dist * static_cast<std::size_t>(items_), static_cast<std::size_t>(items_), rng);
    return {s, static_cast<Observation>(item), arm_value(s, action)};
  }
  const auto& sc = model_.scenario();
  int teacher = model_.teacher_of(action);
  if (teacher < 0) teacher = static_cast<int>(rng.below(static_cast<std::uint64_t>(model_.num_teachers())));
  const auto pair = static_cast<int>(sample_cdf(pair_cdf_, 0, pair_cdf_.size(), rng));
  const auto& q = sc.query_profile[static_cast<std::size_t>(pair)];
  const auto& u = model_.grid().utilities();
  const double p = HubModel::prefer_second_probability(sc.teachers[static_cast<std::size_t>(teacher)].beta,
                                                       u(utility_[s], q.first), u(utility_[s], q.second));
  const int label = rng.bernoulli(p) ? 1 : 0;
  return {s, (teacher * pairs_ + pair) * 2 + label, 0.0 - sc.teachers[static_cast<std::size_t>(teacher)].cost};
}

double HubPlanningModel::observation_weight(State, int action, State next, Observation o) const {
  if (model_.is_arm(action))
    return model_.grid().distributions()(arm_dist_[next * static_cast<std::size_t>(arms_) + static_cast<std::size_t>(action)], o);
  const int label = o % 2;
  const int pair = (o / 2) % pairs_;
  const int teacher = (o / 2) / pairs_;
  const auto& sc = model_.scenario();
  const auto& q = sc.query_profile[static_cast<std::size_t>(pair)];
  const auto& u = model_.grid().utilities();
  const double beta = sc.teachers[static_cast<std::size_t>(teacher)].beta;
  const double ui = u(utility_[next], q.first), uj = u(utility_[next], q.second);
  return label == 1 ? HubModel::prefer_second_probability(beta, ui, uj) : HubModel::prefer_second_probability(beta, uj, ui);
}

void HubPlanningModel::set_root_belief(const ProductBelief& belief) {
  root_utility_cdf_.clear();
  double c = 0.0;
  for (Eigen::Index v = 0; v < belief.utility_weights().size(); ++v) root_utility_cdf_.push_back(c += belief.utility_weights()[v]);
  root_arm_cdf_.clear();
  for (int k = 0; k < arms_; ++k) {
    c = 0.0;
    for (Eigen::Index d = 0; d < belief.arm_weights(k).size(); ++d) root_arm_cdf_.push_back(c += belief.arm_weights(k)[d]);
  }
}

HubPlanningModel::State HubPlanningModel::sample_particle(Rng& rng) {
  if (root_utility_cdf_.empty()) throw std::logic_error("HubPlanningModel: set_root_belief first");
  const auto id = static_cast<State>(utility_.size());
  utility_.push_back(static_cast<std::uint32_t>(sample_cdf(root_utility_cdf_, 0, root_utility_cdf_.size(), rng)));
  const std::size_t nd = model_.grid().num_distributions();
  const auto& u = model_.grid().utilities();
  const auto& d = model_.grid().distributions();
  int best = 0;
  for (int k = 0; k < arms_; ++k) {
    const auto dist = static_cast<std::uint32_t>(sample_cdf(root_arm_cdf_, static_cast<std::size_t>(k) * nd, nd, rng));
    arm_dist_.push_back(dist);
    values_.push_back(u.row(utility_[id]).dot(d.row(dist)));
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
