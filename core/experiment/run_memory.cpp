#include "experiment/run_memory.h"

#include <algorithm>

#include "scenario/scenario_error.h"

namespace hublab {
namespace {

// The largest working memory among `policies` over `steps`, and whose it is.
std::pair<double, const PolicyFactory*> most_demanding(const std::vector<const PolicyFactory*>& policies, int steps) {
  std::pair<double, const PolicyFactory*> best{0.0, nullptr};
  for (const auto* p : policies) {
    const double bytes = p->memory_bytes(steps);
    if (!best.second || bytes > best.first) best = {bytes, p};
  }
  return best;
}

}  // namespace

double run_memory_bytes(const Scenario& sc, const std::vector<const PolicyFactory*>& policies, int steps, int concurrent,
                        double stored_records, double front_end_bytes) {
  const GridCounts g = grid_counts(sc);
  const double episode = episode_belief_bytes(g.utility_vectors, g.distributions, g.items, g.arms) +
                         most_demanding(policies, steps).first +
                         16.0 * steps;  // step codes in a vector that doubles, the record's copy, its line of text
  // belief_memory_bytes already holds one episode's belief.
  // A stored record: its step codes and the policy's final estimates.
  const double record = 4.0 * steps + 8.0 * (g.items + g.arms) + 256.0;
  return belief_memory_bytes(sc) + front_end_bytes + std::max(concurrent, 1) * episode + stored_records * record -
         episode_belief_bytes(g.utility_vectors, g.distributions, g.items, g.arms);
}

void check_run_memory(const Scenario& sc, const std::vector<const PolicyFactory*>& policies, int steps, int concurrent,
                      double stored_records, const ValidationLimits& limits, double front_end_bytes) {
  const double bytes = run_memory_bytes(sc, policies, steps, concurrent, stored_records, front_end_bytes);
  if (bytes <= static_cast<double>(limits.memory_bytes)) return;
  const auto [policy_bytes, policy] = most_demanding(policies, steps);
  std::string what = "the run needs about " + human_bytes(bytes);
  if (concurrent > 1) what += " (" + std::to_string(concurrent) + " episodes at once)";
  if (policy && policy_bytes > 0)
    what += ", of which " + policy->label() + " takes up to " + human_bytes(policy_bytes) + " per episode";
  throw ScenarioError("policy", what + "; the memory limit is " + human_bytes(static_cast<double>(limits.memory_bytes)) +
                                    ": lower the policy's options (a planner's queries or max_nodes; `hublab list`), run fewer jobs, "
                                    "or raise the limit");
}

}  // namespace hublab
