#include "scenario/task_select.h"

#include <algorithm>
#include <optional>
#include <set>
#include <string_view>

#include "random/rng.h"
#include "scenario/grid.h"
#include "scenario/scenario_error.h"

namespace hublab {
namespace {

bool all_digits(const std::string& s) {
  return !s.empty() && s.size() <= 19 && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

constexpr std::string_view kPriorPrefix = "prior:";
// More draws than this (a spec typed by hand) is a mistake, not an experiment.
constexpr std::uint64_t kMaxPriorTasks = 1000000;

// The number N of "prior:N", or nullopt for another kind of spec.
std::optional<std::uint64_t> prior_count(const std::string& spec) {
  if (spec.rfind(kPriorPrefix, 0) != 0) return std::nullopt;
  const std::string n = spec.substr(kPriorPrefix.size());
  if (!all_digits(n) || std::stoull(n) < 1 || std::stoull(n) > kMaxPriorTasks)
    throw ScenarioError("tasks", "\"" + spec.substr(0, 40) + "\": expected prior:N with N from 1 to " + std::to_string(kMaxPriorTasks));
  return std::stoull(n);
}

// The prior weights of item or arm i (empty: uniform).
const std::vector<double>& weights_of(const std::vector<std::vector<double>>& all, std::size_t i) {
  static const std::vector<double> uniform;
  return all.empty() ? uniform : all[i];
}

// One index drawn with the scenario's weights (uniform when it gives none).
std::uint64_t draw_level(const std::vector<double>& weights, std::size_t count, Rng& rng) {
  return weights.empty() ? rng.below(count) : rng.categorical(weights);
}

double positive_count(const std::vector<double>& weights, std::size_t count) {
  return weights.empty() ? static_cast<double>(count) : static_cast<double>(std::count_if(weights.begin(), weights.end(), [](double w) { return w > 0.0; }));
}

// N distinct 1-based state indices (HypothesisGrid::state_index) drawn from
// the prior, in the order drawn.
std::vector<std::uint64_t> prior_state_indices(const Scenario& sc, const HypothesisGrid& grid, std::uint64_t n, std::uint64_t seed) {
  const std::size_t items = sc.utility_levels.size();
  const std::size_t arms = sc.arms.size();
  double states = 1.0;  // with positive prior probability
  for (std::size_t i = 0; i < items; ++i) states *= positive_count(weights_of(sc.prior.utility, i), sc.utility_levels[i].size());
  for (std::size_t k = 0; k < arms; ++k) states *= positive_count(weights_of(sc.prior.arms, k), grid.num_distributions());
  if (grid.joint_size() / static_cast<double>(grid.num_beta_profiles()) > 9.2e18)
    throw ScenarioError("tasks", "prior:N names its tasks by state index, and this grid has more states than an index can name (2^63)");
  if (static_cast<double>(n) > states)
    throw ScenarioError("tasks", "prior:" + std::to_string(n) + " asks for more distinct tasks than the prior's " + std::to_string(static_cast<std::uint64_t>(states)) + " states");
  Rng rng(derive_seed(seed, {0x7461736b73ULL}));  // "tasks": a stream no episode uses
  std::set<std::uint64_t> seen;
  std::vector<std::uint64_t> out;
  // A prior concentrated on few of its states could take forever to show N
  // distinct ones: give up after many times N draws.
  const std::uint64_t max_draws = 100 * n + 10000;
  for (std::uint64_t draws = 0; out.size() < n; ++draws) {
    if (draws == max_draws)
      throw ScenarioError("tasks", "prior:" + std::to_string(n) + ": " + std::to_string(max_draws) + " draws from the prior gave only " + std::to_string(out.size()) +
                                       " distinct states (it is too concentrated for that many tasks)");
    std::vector<double> utility;
    for (std::size_t i = 0; i < items; ++i) {
      const std::uint64_t level = draw_level(weights_of(sc.prior.utility, i), sc.utility_levels[i].size(), rng);
      utility.push_back(sc.utility_levels[i][level]);
    }
    HubState state;
    state.utility = *grid.find_utility(utility);  // levels of the grid's own items: always found
    for (std::size_t k = 0; k < arms; ++k) {
      const std::uint64_t d = draw_level(weights_of(sc.prior.arms, k), grid.num_distributions(), rng);
      state.arms.push_back(static_cast<std::uint32_t>(d));
    }
    const std::uint64_t index = grid.state_index(state);
    if (seen.insert(index).second) out.push_back(index);
  }
  return out;
}

}  // namespace

std::vector<Task> select_tasks(const Scenario& scenario, const std::vector<std::string>& specs, std::uint64_t seed) {
  std::vector<Task> out;
  const HypothesisGrid grid(scenario);
  for (const auto& spec : specs) {
    if (spec == "all") {
      if (scenario.tasks.empty())
        throw ScenarioError("tasks", "the scenario lists no tasks: name a state index or add \"truth\"/\"tasks\"");
      out.insert(out.end(), scenario.tasks.begin(), scenario.tasks.end());
      continue;
    }
    if (const auto n = prior_count(spec)) {
      for (const std::uint64_t index : prior_state_indices(scenario, grid, *n, seed))
        out.push_back(grid.task_of(grid.state_from_index(index), std::to_string(index)));
      continue;
    }
    const auto named = std::find_if(scenario.tasks.begin(), scenario.tasks.end(), [&](const Task& t) { return t.name == spec; });
    if (named != scenario.tasks.end()) {
      out.push_back(*named);
    } else if (all_digits(spec) && std::stoull(spec) >= 1) {
      out.push_back(grid.task_of(grid.state_from_index(std::stoull(spec)), spec));
    } else {
      throw ScenarioError("tasks", "\"" + spec + "\" is neither \"all\", a task of the scenario, a state index >= 1 nor prior:N");
    }
  }
  if (out.empty()) throw ScenarioError("tasks", "no task selected");
  std::set<std::string> names;
  for (const auto& t : out)
    if (!names.insert(t.name).second) throw ScenarioError("tasks", "task \"" + t.name + "\" selected twice");
  return out;
}

}  // namespace hublab
