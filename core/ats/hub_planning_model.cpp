#include "ats/hub_planning_model.h"

#include <algorithm>
#include <span>
#include <stdexcept>

namespace hublab {

HubPlanningModel::HubPlanningModel(const HubModel& model, double planning_discount, double table_limit)
    : model_(model), discount_(planning_discount), arms_(model.num_arms()), items_(model.grid().num_items()),
      pairs_(static_cast<int>(model.scenario().query_profile.size())), teachers_(model.num_teachers()),
      num_actions_(model.num_actions()), distributions_(model.grid().num_distributions()), general_(model.selection() == Selection::General),
      chooses_pairs_(model.chooses_pairs()) {
  for (const auto& t : model.scenario().teachers) query_reward_.push_back(0.0 - t.cost);
  double c = 0.0;
  for (int q = 0; q < pairs_; ++q) pair_cdf_.push_back(c += model.query_pair_probability(q));
  const auto& d = model.grid().distributions();
  dist_cdf_.reserve(static_cast<std::size_t>(d.rows()) * static_cast<std::size_t>(items_));
  item_probability_.reserve(dist_cdf_.capacity());
  for (Eigen::Index r = 0; r < d.rows(); ++r) {
    double acc = 0.0;
    for (int i = 0; i < items_; ++i) {
      item_probability_.push_back(d(r, i));
      dist_cdf_.push_back(acc += d(r, i));
    }
  }
  // Arm values of every (utility vector, distribution) pair, unless the table
  // would be large (then they are computed per particle).
  const auto& u = model.grid().utilities();
  if (static_cast<double>(u.rows()) * static_cast<double>(d.rows()) <= table_limit) {
    const Eigen::MatrixXd table = u * d.transpose();
    value_table_.resize(static_cast<std::size_t>(table.size()));
    for (Eigen::Index v = 0; v < table.rows(); ++v)
      for (Eigen::Index r = 0; r < table.cols(); ++r) value_table_[static_cast<std::size_t>(v * table.cols() + r)] = table(v, r);
  }
  // Each answer's probability under every utility vector, unless that table would be large.
  codes_ = static_cast<std::size_t>(model.num_teachers()) * static_cast<std::size_t>(pairs_) * 2;
  if (static_cast<double>(u.rows()) * static_cast<double>(codes_) <= table_limit) {
    answer_table_.resize(static_cast<std::size_t>(u.rows()) * codes_);
    for (std::size_t v = 0; v < static_cast<std::size_t>(u.rows()); ++v)
      for (std::size_t o = 0; o < codes_; ++o) answer_table_[v * codes_ + o] = compute_answer_likelihood(v, static_cast<Observation>(o));
  }
}

double HubPlanningModel::compute_answer_likelihood(std::size_t v, Observation code) const {
  return model_.answer_probability(v, (code / 2) / pairs_, (code / 2) % pairs_, code % 2);
}

double HubPlanningModel::memory_bytes(const GridCounts& g, double particles) {
  const double table = g.utility_vectors * g.distributions;
  const double answers = g.utility_vectors * g.teachers * g.pairs * 2.0;
  // The root's factors as guided tables (8 bytes of running sum and 4 of
  // guide per entry); the cumulative tables of pairs and of items per
  // distribution, and the items' probabilities; the value table and, while it
  // is built, Eigen's copy of it; the answer table; then each particle's
  // utility index, distributions, values and best arm, in vectors that grow
  // by doubling.
  return 12.0 * (g.utility_vectors + g.arms * g.distributions) + 8.0 * (2.0 * g.pairs + 2.0 * g.distributions * g.items) +
         (table <= kTableLimit ? 16.0 * table : 0.0) + (answers <= kTableLimit ? 8.0 * answers : 0.0) + 2.0 * particles * (4.0 + 12.0 * g.arms + 4.0);
}

void HubPlanningModel::set_root_belief(const ProductBelief& belief) {
  const auto span_of = [](const Eigen::VectorXd& w) { return std::span<const double>(w.data(), static_cast<std::size_t>(w.size())); };
  root_utility_.assign(span_of(belief.utility_weights()));
  root_arms_.resize(static_cast<std::size_t>(arms_));
  for (int k = 0; k < arms_; ++k) root_arms_[static_cast<std::size_t>(k)].assign(span_of(belief.arm_weights(k)));
}

HubPlanningModel::State HubPlanningModel::sample_particle(Rng& rng) {
  if (root_utility_.size() == 0) throw std::logic_error("HubPlanningModel: set_root_belief first");
  const auto utility = static_cast<std::uint32_t>(root_utility_.draw(rng));
  scratch_arms_.resize(static_cast<std::size_t>(arms_));
  for (std::size_t k = 0; k < scratch_arms_.size(); ++k) scratch_arms_[k] = static_cast<std::uint32_t>(root_arms_[k].draw(rng));
  return add_particle(utility, scratch_arms_.data());
}

HubPlanningModel::State HubPlanningModel::add_particle(std::uint32_t utility, const std::uint32_t* arms) {
  const auto id = static_cast<State>(utility_.size());
  utility_.push_back(utility);
  const std::size_t nd = distributions_;
  const auto& u = model_.grid().utilities();
  const auto& d = model_.grid().distributions();
  int best = 0;
  double best_value = 0.0;  // kept here, not read back from values_ (a store's round trip per arm)
  for (int k = 0; k < arms_; ++k) {
    const std::uint32_t dist = arms[k];
    arm_dist_.push_back(dist);
    const double value = value_table_.empty() ? u.row(utility).dot(d.row(dist)) : value_table_[utility * nd + dist];
    values_.push_back(value);
    // The first best, picked by selects: which arm a drawn state favours is unpredictable.
    const bool better = k == 0 || value > best_value;
    best = better ? k : best;
    best_value = better ? value : best_value;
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
  if (is_arm(action)) {
    o.item = code;
    return o;
  }
  o.label = code % 2;
  o.pair = (code / 2) % pairs_;
  o.teacher = (code / 2) / pairs_;
  return o;
}

}  // namespace hublab
