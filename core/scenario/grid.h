// The hypothesis grid of a HUB: every utility vector and every candidate arm
// distribution the agent considers, and the conversions between a state's
// values and its indices.
//
// A state of the HUB-POMDP (Definition 4.1) is a utility vector and one
// distribution per arm. It is stored as indices: `utility` into the table of
// utility vectors (mixed radix, first item fastest) and `arms[k]` into the
// shared list of candidate distributions.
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
  // Builds the tables; the scenario must have passed validate_scenario().
  explicit HypothesisGrid(const Scenario& scenario);

  int num_items() const { return num_items_; }
  int num_arms() const { return num_arms_; }
  std::size_t num_utility_vectors() const { return static_cast<std::size_t>(utilities_.rows()); }
  std::size_t num_distributions() const { return static_cast<std::size_t>(distributions_.rows()); }

  // Row v is utility vector v (one column per item).
  const Eigen::MatrixXd& utilities() const { return utilities_; }
  // Row d is candidate distribution d (one column per item).
  const RowMajorMatrix& distributions() const { return distributions_; }
  // The level index of item i in utility vector v.
  int level_of(std::size_t v, int item) const;
  const std::vector<double>& levels(int item) const { return levels_[static_cast<std::size_t>(item)]; }

  std::optional<std::uint32_t> find_utility(const std::vector<double>& values) const;
  std::optional<std::uint32_t> find_distribution(const std::vector<double>& probabilities) const;

  // The state of a task. Throws ScenarioError (field `field`) if it is off the grid.
  HubState state_of(const Task& task, const std::string& field = "task") const;
  // The task (values) of a state.
  Task task_of(const HubState& state, std::string name) const;

  // Number of joint states |U| * D^K (a double: it overflows integers quickly).
  double joint_size() const;
  // The paper's decoding of a 1-based state index s (PROTOCOL.md section 1):
  // i = s - 1, r = i mod joint_size, utility = r mod |U|, and the remaining
  // quotient is the arm indices in mixed radix, first arm fastest.
  HubState state_from_index(std::uint64_t one_based_index) const;

  // Expected utility dot(u, d_k) of pulling arm k in `state`.
  double arm_value(const HubState& state, int arm) const;
  // The arm with the highest expected utility (lowest index on ties).
  int best_arm(const HubState& state) const;

 private:
  int num_items_ = 0;
  int num_arms_ = 0;
  std::vector<std::vector<double>> levels_;
  std::vector<std::size_t> strides_;
  Eigen::MatrixXd utilities_;
  RowMajorMatrix distributions_;
};

}  // namespace hublab
