// The HUB-POMDP of Definition 4.1 as a generative model with explicit
// observation likelihoods.
//
// State: a grid state (HubState); it never changes (T(s, a) = s).
// Actions: 0..K-1 pull arm k. Then the queries: under specific selection one
// group per teacher m (it answers), under general selection one group whose
// answering teacher is drawn uniformly at random, the observation saying who
// answered. A group is one action when the query profile draws the pair
// (query_choice "profile", the paper's HUB), or one action per profile pair
// when the agent chooses it ("agent"): action K + g |Q| + q asks group g
// about pair q.
// Reward R(s, a): the arm's expected utility dot(u, d_k), or minus the query
// cost of the teacher who answered.
// Observation of an arm pull: an item i ~ d_k. Of a query: an ordered pair q
// from the query profile Q, and a label, 1 when the second item is preferred:
//   P(label = 1 | s, teacher m, q = (i, j)) = sigmoid(beta_m * (u_j - u_i)).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "model/answer_table.h"
#include "random/rng.h"
#include "scenario/grid.h"
#include "scenario/scenario.h"

namespace hublab {

enum class Selection { Specific, General };

struct Observation {
  int item = -1;     // arm pulls: the item drawn; -1 for queries
  int pair = -1;     // queries: index into the query profile
  int label = -1;    // queries: 1 when the pair's second item is preferred, else 0
  int teacher = -1;  // queries: the teacher who answered
  bool is_query() const { return pair >= 0; }
  bool operator==(const Observation&) const = default;
};

class HubModel {
 public:
  // Copies `scenario`, which must be valid (validate_scenario): the model owns
  // everything it refers to, so nothing it hands out can dangle. A generated
  // grid's list of distributions (arm_resolution > 0) is not kept in the copy:
  // grid().distributions() holds them, and on a large grid the list would be
  // the largest thing in memory after the belief.
  HubModel(const Scenario& scenario, Selection selection);
  // The same HUB under another selection mode, sharing this model's scenario
  // and grid tables (an experiment runs policies of both modes).
  HubModel(const HubModel& shared, Selection selection);

  const Scenario& scenario() const { return *scenario_; }
  const HypothesisGrid& grid() const { return *grid_; }
  Selection selection() const { return selection_; }
  double discount() const { return scenario_->discount; }

  int num_arms() const { return scenario_->num_arms(); }
  int num_teachers() const { return scenario_->num_teachers(); }
  int num_actions() const { return num_arms() + query_groups() * pairs_per_query(); }
  bool is_arm(int action) const { return action < num_arms(); }
  // Whether the agent chooses the pair a query compares (QueryChoice::Agent).
  bool chooses_pairs() const { return scenario_->query_choice == QueryChoice::Agent; }
  // The teacher a query action asks; -1 for arms and for the general query.
  int teacher_of(int action) const {
    return is_arm(action) || selection_ == Selection::General ? -1 : (action - num_arms()) / pairs_per_query();
  }
  // The pair a query action asks about; -1 for arms and when the profile draws it.
  int pair_of(int action) const { return is_arm(action) || !chooses_pairs() ? -1 : (action - num_arms()) % pairs_per_query(); }
  // The action that asks teacher m (specific selection; any m under general)
  // about `pair` (needed, and only allowed, when the agent chooses pairs).
  int query_action(int teacher, int pair = -1) const;
  // A query of teacher m as the paper's HUB poses it: the profile's pair
  // drawn by its weights when the agent chooses pairs (one draw from `rng`),
  // no draw otherwise. The rule of the policies that do not choose pairs.
  int profile_query_action(int teacher, Rng& rng) const;
  std::string action_name(int action) const;
  // An observation in words: the item drawn ("Theory"), or the answer
  // ("Professor 3: Theory > Benchmark", winner first).
  std::string observation_text(const Observation& obs) const;
  // Throws ScenarioError(field) unless 0 <= action < num_actions().
  void check_action(int action, const std::string& field) const;

  // Expected immediate reward R(s, a); for the general query, minus the mean cost.
  double expected_reward(const HubState& s, int action) const;
  // The expected cost of a query action: its teacher's, or under general
  // selection the mean over the teachers (who is drawn uniformly).
  double query_cost(int action) const;
  // The reward of a step that produced `obs`: arm value, or minus the answering teacher's cost.
  double step_reward(const HubState& s, int action, const Observation& obs) const;

  // Draws an observation from O(. | s, a). Draw order: (general: teacher,) item
  // or pair, then label; one draw each.
  Observation sample_observation(const HubState& s, int action, Rng& rng) const;
  // O(obs | s, a), including the query profile's and teacher choice's probability.
  double observation_probability(const HubState& s, int action, const Observation& obs) const;
  // The state-independent factor of O(obs | s, a): 1 for a pull; for a query,
  // the pair's probability (the profile's weight, or 1 for the pair the agent
  // chose) times the teacher's (1, or 1/M under general selection).
  double observation_prior(int action, const Observation& obs) const;
  // Appends every observation `action` can produce: each item for a pull; each
  // (teacher, pair, label) for a query, in that nesting order (the agent's
  // pair only, when it chooses).
  void observations(int action, std::vector<Observation>& out) const;

  // P(label | utility hypothesis, teacher, pair): the answer's likelihood alone, without the
  // pair's and the teacher's probability (model/answer_table.h).
  double answer_probability(std::size_t utility, int teacher, int pair, int label) const;
  // The answer likelihoods every belief reads.
  const AnswerTable& answers() const { return *answers_; }

  double query_pair_probability(int pair) const { return pair_probabilities_[static_cast<std::size_t>(pair)]; }

 private:
  std::shared_ptr<const Scenario> scenario_;
  std::shared_ptr<const HypothesisGrid> grid_;
  std::shared_ptr<const AnswerTable> answers_;  // refers to *grid_
  Selection selection_;
  int query_groups() const { return selection_ == Selection::Specific ? num_teachers() : 1; }
  int pairs_per_query() const { return chooses_pairs() ? static_cast<int>(pair_probabilities_.size()) : 1; }
  std::vector<double> pair_probabilities_;
};

// sum_{i < n} gamma^i: what n more steps of a constant unit reward are worth (0 for n <= 0).
double discounted_steps(double gamma, int n);

}  // namespace hublab
