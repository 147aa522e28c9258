#include "model/hub_model.h"

#include <cmath>
#include <stdexcept>

#include "scenario/scenario_error.h"

namespace hublab {

HubModel::HubModel(const Scenario& scenario, Selection selection)
    : scenario_(std::make_shared<const Scenario>(copy_without_generated_list(scenario))),
      grid_(std::make_shared<const HypothesisGrid>(scenario)), answers_(std::make_shared<const AnswerTable>(*grid_)), selection_(selection) {
  double total = 0.0;
  for (const auto& q : scenario_->query_profile) total += q.weight;
  for (const auto& q : scenario_->query_profile) pair_probabilities_.push_back(q.weight / total);
}

HubModel::HubModel(const HubModel& shared, Selection selection)
    : scenario_(shared.scenario_), grid_(shared.grid_), answers_(shared.answers_), selection_(selection),
      pair_probabilities_(shared.pair_probabilities_) {}

std::string HubModel::observation_text(const Observation& obs) const {
  const auto& sc = *scenario_;
  if (!obs.is_query()) return sc.items[static_cast<std::size_t>(obs.item)];
  const auto& q = sc.query_profile[static_cast<std::size_t>(obs.pair)];
  const int winner = obs.label == 1 ? q.second : q.first;
  const int loser = obs.label == 1 ? q.first : q.second;
  return sc.teachers[static_cast<std::size_t>(obs.teacher)].name + ": " + sc.items[static_cast<std::size_t>(winner)] + " > " +
         sc.items[static_cast<std::size_t>(loser)];
}

int HubModel::query_action(int teacher, int pair) const {
  if ((pair >= 0) != chooses_pairs())
    throw std::invalid_argument(chooses_pairs() ? "HubModel::query_action: the agent chooses the pair: name one"
                                                : "HubModel::query_action: the query profile draws the pair");
  const int group = selection_ == Selection::Specific ? teacher : 0;
  return num_arms() + group * pairs_per_query() + (pair >= 0 ? pair : 0);
}

int HubModel::profile_query_action(int teacher, Rng& rng) const {
  if (!chooses_pairs()) return query_action(teacher);
  const auto pair = static_cast<int>(rng.categorical(pair_probabilities_));
  return query_action(teacher, pair);
}

std::string HubModel::action_name(int action) const {
  if (is_arm(action)) return "pull " + scenario_->arms[static_cast<std::size_t>(action)];
  std::string name = selection_ == Selection::General ? "query" : "ask " + scenario_->teachers[static_cast<std::size_t>(teacher_of(action))].name;
  if (const int q = pair_of(action); q >= 0) {
    const auto& pair = scenario_->query_profile[static_cast<std::size_t>(q)];
    name += ": " + scenario_->items[static_cast<std::size_t>(pair.first)] + " or " + scenario_->items[static_cast<std::size_t>(pair.second)] + "?";
  }
  return name;
}

void HubModel::check_action(int action, const std::string& field) const {
  if (action < 0 || action >= num_actions())
    throw ScenarioError(field, "action " + std::to_string(action) + " out of range [0, " + std::to_string(num_actions()) + ")");
}

double HubModel::expected_reward(const HubState& s, int action) const {
  return is_arm(action) ? grid_->arm_value(s, action) : 0.0 - query_cost(action);
}

double HubModel::query_cost(int action) const {
  if (selection_ == Selection::Specific) return scenario_->teachers[static_cast<std::size_t>(teacher_of(action))].cost;
  double total = 0.0;
  for (const auto& t : scenario_->teachers) total += t.cost;
  return total / num_teachers();
}

double HubModel::step_reward(const HubState& s, int action, const Observation& obs) const {
  if (is_arm(action)) return grid_->arm_value(s, action);
  return 0.0 - scenario_->teachers[static_cast<std::size_t>(obs.teacher)].cost;
}

Observation HubModel::sample_observation(const HubState& s, int action, Rng& rng) const {
  Observation obs;
  if (is_arm(action)) {
    const auto& d = grid_->distributions().row(s.arms[static_cast<std::size_t>(action)]);
    obs.item = static_cast<int>(rng.categorical(std::span<const double>(d.data(), static_cast<std::size_t>(d.size()))));
    return obs;
  }
  obs.teacher = selection_ == Selection::General ? static_cast<int>(rng.below(static_cast<std::uint64_t>(num_teachers())))
                                                 : teacher_of(action);
  obs.pair = chooses_pairs() ? pair_of(action) : static_cast<int>(rng.categorical(pair_probabilities_));
  obs.label = rng.bernoulli(answer_probability(s.utility, obs.teacher, obs.pair, 1)) ? 1 : 0;
  return obs;
}

double HubModel::observation_probability(const HubState& s, int action, const Observation& obs) const {
  if (is_arm(action)) {
    if (obs.item < 0 || obs.item >= grid_->num_items()) return 0.0;
    return grid_->distributions()(s.arms[static_cast<std::size_t>(action)], obs.item);
  }
  if (obs.pair < 0 || obs.pair >= static_cast<int>(pair_probabilities_.size()) || obs.teacher < 0 ||
      obs.teacher >= num_teachers() || (obs.label != 0 && obs.label != 1))
    return 0.0;
  if (selection_ == Selection::Specific && obs.teacher != teacher_of(action)) return 0.0;
  if (chooses_pairs() && obs.pair != pair_of(action)) return 0.0;
  return observation_prior(action, obs) * answer_probability(s.utility, obs.teacher, obs.pair, obs.label);
}

double HubModel::answer_probability(std::size_t utility, int teacher, int pair, int label) const {
  const auto& q = scenario_->query_profile[static_cast<std::size_t>(pair)];
  return answers_->probability(utility, teacher, q.first, q.second, label);
}

double HubModel::observation_prior(int action, const Observation& obs) const {
  if (is_arm(action)) return 1.0;
  const double p_teacher = selection_ == Selection::General ? 1.0 / num_teachers() : 1.0;
  if (chooses_pairs()) return obs.pair == pair_of(action) ? p_teacher : 0.0;  // the agent's pair, for sure
  return p_teacher * pair_probabilities_[static_cast<std::size_t>(obs.pair)];
}

void HubModel::observations(int action, std::vector<Observation>& out) const {
  if (is_arm(action)) {
    for (int i = 0; i < grid_->num_items(); ++i) out.push_back({i, -1, -1, -1});
    return;
  }
  const int first = selection_ == Selection::Specific ? teacher_of(action) : 0;
  const int last = selection_ == Selection::Specific ? first + 1 : num_teachers();
  const int first_pair = chooses_pairs() ? pair_of(action) : 0;
  const int last_pair = chooses_pairs() ? first_pair + 1 : static_cast<int>(pair_probabilities_.size());
  for (int t = first; t < last; ++t)
    for (int q = first_pair; q < last_pair; ++q)
      for (int label = 0; label < 2; ++label) out.push_back({-1, q, label, t});
}

double discounted_steps(double gamma, int n) {
  if (n <= 0) return 0.0;
  return gamma == 1.0 ? n : (1.0 - std::pow(gamma, n)) / (1.0 - gamma);
}

}  // namespace hublab
