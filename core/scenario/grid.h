// The hypothesis grid of a HUB: every utility vector and every candidate arm
// distribution the agent considers, and the conversions between a state's
// values and its indices.
//
// A state of the HUB-POMDP (Definition 4.1) is a utility vector and one
// distribution per arm. It is stored as indices: `utility` into the table of
// utility hypotheses and `arms[k]` into the shared list of candidate
// distributions.
//
// A utility hypothesis is a utility vector and, when some teachers'
// rationality is unknown (Teacher::beta_candidates), one candidate beta for
// each of them: the answers' likelihood depends on both, and on nothing else,
// so they form one factor of the belief. Its index is mixed radix, the items'
// level indices first (first item fastest), then the unknown teachers'
// candidate indices (first teacher fastest). With every beta known the
// hypotheses are exactly the utility vectors.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "scenario/scenario.h"

namespace hublab {

// Candidate distributions are read one row at a time (sampling an item), so the
// table is row-major; utilities are read one item column at a time (belief
// updates), so that table stays column-major.
using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct HubState {
  std::uint32_t utility = 0;
  std::vector<std::uint32_t> arms;
  bool operator==(const HubState&) const = default;
};

class HypothesisGrid {
 public:
  // The index of a distinct utility value (utility_values); validation keeps their count within it.
  using ValueIndex = std::uint16_t;
  static constexpr std::size_t kMaxUtilityValues = 65535;

  // Builds the tables; the scenario must have passed validate_scenario().
  explicit HypothesisGrid(const Scenario& scenario);

  int num_items() const { return num_items_; }
  int num_arms() const { return num_arms_; }
  int num_teachers() const { return static_cast<int>(beta_values_.size()); }
  // The number of utility hypotheses |U|: utility vectors times beta profiles.
  std::size_t num_utility_vectors() const { return static_cast<std::size_t>(utilities_.rows()); }
  // The number of distinct utility vectors: hypothesis h's is row h mod this one
  // (the items' levels come first in the mixed radix).
  std::size_t num_plain_utility_vectors() const { return plain_utility_vectors_; }
  // The number of beta profiles B (1 when every teacher's beta is known).
  std::size_t num_beta_profiles() const { return num_utility_vectors() / plain_utility_vectors_; }
  bool has_unknown_betas() const { return num_beta_profiles() > 1; }
  // Teacher m's rationality under utility hypothesis h: its beta when known,
  // else the candidate h names.
  double teacher_beta(std::size_t h, int teacher) const {
    const auto& c = beta_values_[static_cast<std::size_t>(teacher)];
    return c.size() == 1 ? c[0] : c[(h / beta_strides_[static_cast<std::size_t>(teacher)]) % c.size()];
  }
  // The index of that candidate among the teacher's beta_candidates (0 when known).
  int beta_level_of(std::size_t h, int teacher) const;
  // The place value of the teacher's candidate index in a hypothesis index (beta_level_of(h) = h / stride mod
  // the candidates' count).
  std::size_t beta_stride(int teacher) const { return beta_strides_[static_cast<std::size_t>(teacher)]; }
  // The teacher's candidate betas (one value, its beta, when known).
  const std::vector<double>& beta_values(int teacher) const { return beta_values_[static_cast<std::size_t>(teacher)]; }
  std::size_t num_distributions() const { return static_cast<std::size_t>(distributions_.rows()); }

  // Row h is utility hypothesis h's utility vector (one column per item).
  const Eigen::MatrixXd& utilities() const { return utilities_; }
  // Row d is candidate distribution d (one column per item).
  const RowMajorMatrix& distributions() const { return distributions_; }
  // The level index of item i in utility hypothesis v.
  int level_of(std::size_t v, int item) const;
  const std::vector<double>& levels(int item) const { return levels_[static_cast<std::size_t>(item)]; }
  // The distinct values among all items' levels, ascending (distinct_utility_values),
  // and the index among them of item i's level l.
  const std::vector<double>& utility_values() const { return values_; }
  ValueIndex value_index(int item, int level) const {
    return value_index_[static_cast<std::size_t>(item)][static_cast<std::size_t>(level)];
  }

  // The hypothesis of these utility values and the teachers' true betas.
  std::optional<std::uint32_t> find_utility(const std::vector<double>& values) const;
  std::optional<std::uint32_t> find_distribution(const std::vector<double>& probabilities) const;

  // The state of a task. Throws ScenarioError (field `field`) if it is off the grid.
  HubState state_of(const Task& task, const std::string& field = "task") const;
  // The task (values) of a state. A task holds no betas: the world's are the
  // teachers' `beta`, and state_of(task_of(s)) == s only for those.
  Task task_of(const HubState& state, std::string name) const;

  // Number of joint states |U| * D^K, |U| counting utility hypotheses (a double: it overflows integers quickly).
  double joint_size() const;
  // The paper's decoding of a 1-based state index s (PROTOCOL.md section 1):
  // i = s - 1, r = i mod joint_size, utility = r mod |U|, and the remaining
  // quotient is the arm indices in mixed radix, first arm fastest. Here |U|
  // counts utility vectors alone; the betas are the teachers' true ones.
  HubState state_from_index(std::uint64_t one_based_index) const;
  // Its inverse: the 1-based index of a state's utility vector and arms, the
  // least one that decodes to them (an index holds no betas: they decode as
  // the true ones). Needs joint_size() / num_beta_profiles() below 2^63.
  std::uint64_t state_index(const HubState& state) const;

  // Expected utility dot(u, d_k) of pulling arm k in `state`.
  double arm_value(const HubState& state, int arm) const;
  // The arm with the highest expected utility (lowest index on ties).
  int best_arm(const HubState& state) const;

 private:
  int num_items_ = 0;
  int num_arms_ = 0;
  std::vector<std::vector<double>> levels_;
  std::vector<double> values_;                            // distinct level values, ascending
  std::vector<std::vector<ValueIndex>> value_index_;  // [item][level]: its index in values_
  std::vector<std::size_t> strides_;
  std::size_t plain_utility_vectors_ = 1;         // utility vectors, without beta profiles
  std::vector<std::vector<double>> beta_values_;  // [teacher]: candidates, or {beta} when known
  std::vector<std::size_t> beta_strides_;         // [teacher]: the place value of its candidate index (unknown teachers)
  std::size_t true_beta_offset_ = 0;              // the hypothesis index's part for the true betas
  Eigen::MatrixXd utilities_;
  RowMajorMatrix distributions_;
};

}  // namespace hublab
