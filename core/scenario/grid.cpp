#include "scenario/grid.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "scenario/scenario_error.h"

namespace hublab {
namespace {

// Grid values are compared with an absolute tolerance: files write 0.5 or 1/3
// to a few digits, and the grid holds the exact double.
constexpr double kGridTolerance = 1e-9;

}  // namespace

HypothesisGrid::HypothesisGrid(const Scenario& scenario)
    : num_items_(scenario.num_items()), num_arms_(scenario.num_arms()), levels_(scenario.utility_levels),
      values_(distinct_utility_values(levels_)) {
  for (const auto& lv : levels_) {  // validation keeps the values below 2^16
    auto& index = value_index_.emplace_back();
    for (double x : lv) index.push_back(static_cast<ValueIndex>(std::lower_bound(values_.begin(), values_.end(), x) - values_.begin()));
  }
  std::size_t count = 1;
  for (const auto& lv : levels_) {
    strides_.push_back(count);
    count *= lv.size();
  }
  plain_utility_vectors_ = count;
  for (const auto& t : scenario.teachers) {
    beta_strides_.push_back(count);
    if (!t.beta_unknown()) {
      beta_values_.push_back({t.beta});
      continue;
    }
    beta_values_.push_back(t.beta_candidates);
    true_beta_offset_ += beta_candidate_index(t).value_or(0) * count;
    count *= t.beta_candidates.size();
  }
  utilities_.resize(static_cast<Eigen::Index>(count), num_items_);
  for (std::size_t v = 0; v < count; ++v)
    for (int i = 0; i < num_items_; ++i)
      utilities_(static_cast<Eigen::Index>(v), i) = levels_[static_cast<std::size_t>(i)][static_cast<std::size_t>(level_of(v, i))];

  const auto& dists = scenario.arm_distributions;
  distributions_.resize(static_cast<Eigen::Index>(dists.size()), num_items_);
  for (std::size_t d = 0; d < dists.size(); ++d)
    for (int i = 0; i < num_items_; ++i) distributions_(static_cast<Eigen::Index>(d), i) = dists[d][static_cast<std::size_t>(i)];
}

int HypothesisGrid::level_of(std::size_t v, int item) const {
  const auto i = static_cast<std::size_t>(item);
  return static_cast<int>((v / strides_[i]) % levels_[i].size());
}

int HypothesisGrid::beta_level_of(std::size_t h, int teacher) const {
  const auto m = static_cast<std::size_t>(teacher);
  return beta_values_[m].size() == 1 ? 0 : static_cast<int>((h / beta_strides_[m]) % beta_values_[m].size());
}

std::optional<std::uint32_t> HypothesisGrid::find_utility(const std::vector<double>& values) const {
  if (values.size() != static_cast<std::size_t>(num_items_)) return std::nullopt;
  std::size_t index = true_beta_offset_;
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::optional<std::size_t> level;
    for (std::size_t l = 0; l < levels_[i].size(); ++l)
      if (std::abs(levels_[i][l] - values[i]) <= kGridTolerance) level = l;
    if (!level) return std::nullopt;
    index += *level * strides_[i];
  }
  return static_cast<std::uint32_t>(index);
}

std::optional<std::uint32_t> HypothesisGrid::find_distribution(const std::vector<double>& probabilities) const {
  if (probabilities.size() != static_cast<std::size_t>(num_items_)) return std::nullopt;
  for (Eigen::Index d = 0; d < distributions_.rows(); ++d) {
    bool same = true;
    for (int i = 0; i < num_items_ && same; ++i)
      same = std::abs(distributions_(d, i) - probabilities[static_cast<std::size_t>(i)]) <= kGridTolerance;
    if (same) return static_cast<std::uint32_t>(d);
  }
  return std::nullopt;
}

HubState HypothesisGrid::state_of(const Task& task, const std::string& field) const {
  HubState state;
  const auto u = find_utility(task.utility);
  if (!u) throw ScenarioError(field + ".utility", "not on the hypothesis grid (each value must be one of its item's utility levels)");
  state.utility = *u;
  if (task.arms.size() != static_cast<std::size_t>(num_arms_))
    throw ScenarioError(field + ".arms", "expected " + std::to_string(num_arms_) + " distributions, one per arm");
  for (std::size_t k = 0; k < task.arms.size(); ++k) {
    const auto d = find_distribution(task.arms[k]);
    if (!d) throw ScenarioError(field + ".arms[" + std::to_string(k) + "]", "not one of the grid's candidate distributions");
    state.arms.push_back(*d);
  }
  return state;
}

Task HypothesisGrid::task_of(const HubState& state, std::string name) const {
  Task task;
  task.name = std::move(name);
  for (int i = 0; i < num_items_; ++i) task.utility.push_back(utilities_(state.utility, i));
  for (auto d : state.arms) {
    std::vector<double> p;
    for (int i = 0; i < num_items_; ++i) p.push_back(distributions_(d, i));
    task.arms.push_back(std::move(p));
  }
  return task;
}

double HypothesisGrid::joint_size() const {
  return static_cast<double>(num_utility_vectors()) * std::pow(static_cast<double>(num_distributions()), num_arms_);
}

HubState HypothesisGrid::state_from_index(std::uint64_t one_based_index) const {
  if (one_based_index == 0) throw ScenarioError("task", "state indices start at 1");
  // Reduce modulo the joint size in two steps so nothing overflows: the utility
  // digit, then one digit per arm (the paper's index also carries time steps,
  // which the modulus discards).
  std::uint64_t rest = one_based_index - 1;
  HubState state;
  const std::uint64_t nu = plain_utility_vectors_;
  const std::uint64_t nd = num_distributions();
  state.utility = static_cast<std::uint32_t>(rest % nu + true_beta_offset_);
  rest /= nu;
  for (int k = 0; k < num_arms_; ++k) {
    state.arms.push_back(static_cast<std::uint32_t>(rest % nd));
    rest /= nd;
  }
  return state;
}

std::uint64_t HypothesisGrid::state_index(const HubState& state) const {
  std::uint64_t index = state.utility % plain_utility_vectors_;
  std::uint64_t radix = plain_utility_vectors_;
  for (const std::uint32_t d : state.arms) {
    index += d * radix;
    radix *= num_distributions();
  }
  return index + 1;
}

double HypothesisGrid::arm_value(const HubState& state, int arm) const {
  return utilities_.row(state.utility).dot(distributions_.row(state.arms[static_cast<std::size_t>(arm)]));
}

int HypothesisGrid::best_arm(const HubState& state) const {
  int best = 0;
  for (int k = 1; k < num_arms_; ++k)
    if (arm_value(state, k) > arm_value(state, best)) best = k;
  return best;
}

}  // namespace hublab
