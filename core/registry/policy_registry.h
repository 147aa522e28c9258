// Every policy by name: what the CLI's --policy, `hublab list` and the web
// page's menu offer. The registry sits above policy/ and ats/ (it is the one
// place that knows them all); each policy contributes one PolicyEntry.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "policy/policy_entry.h"
#include "policy/policy_options.h"
#include "scenario/scenario.h"

namespace hublab {

// A policy as a menu shows it: its options come from the same getters that
// parse them (PolicyOptions::schema), read with no option given.
struct PolicyInfo {
  std::string name;
  std::string summary;
  bool reads_truth = false;  // a reference line, not an agent
  std::vector<OptionSchema> options;
};

// Every registered policy in menu order, its options described against
// `scenario` (naive's teacher choices are the scenario's teachers).
std::vector<PolicyInfo> list_policies(const Scenario& scenario);
// The same against a built-in scenario, for listings without one.
std::vector<PolicyInfo> list_policies();

// One line per option, "T=50 (int in [0, 100000000]): exploration steps".
std::string options_help(const PolicyInfo& info);

// A parsed, checked specification, ready to build one policy per episode. It
// owns what it needs: the scenario it was checked against may go away.
class PolicyFactory {
 public:
  // Checks the specification against the scenario (unknown policy or option,
  // out-of-range value: ScenarioError naming it).
  PolicyFactory(const PolicySpec& spec, const Scenario& scenario);

  const std::string& label() const { return spec_.text; }
  // The teacher-selection mode of the POMDP this policy acts in.
  Selection selection() const { return recipe_.selection; }
  bool reads_truth() const { return recipe_.reads_truth; }
  std::unique_ptr<Policy> make(const PolicyContext& ctx) const { return recipe_.make(ctx); }
  // PolicyRecipe::memory_bytes, 0 where the policy does not count it.
  double memory_bytes(int steps) const { return recipe_.memory_bytes ? recipe_.memory_bytes(steps) : 0.0; }
  // PolicyRecipe::step_work, or the belief update alone where the policy does not count it.
  StepWork step_work(const Scenario& scenario) const {
    return recipe_.step_work ? recipe_.step_work() : belief_update_work(grid_counts(scenario));
  }

 private:
  PolicySpec spec_;
  PolicyRecipe recipe_;
};

}  // namespace hublab
