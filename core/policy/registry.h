// Every policy by name: what the CLI's --policy and the web page's menu offer.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "policy/policy.h"
#include "policy/policy_options.h"

namespace hublab {

struct PolicyInfo {
  std::string name;
  std::string summary;
  std::string options_help;  // "T=50 exploration steps; teacher=median-beta ..."
  bool reads_truth = false;  // a reference line, not an agent
};

// A parsed, checked specification, ready to build one policy per episode.
class PolicyFactory {
 public:
  // Checks the specification against the scenario (unknown policy or option,
  // out-of-range value: ScenarioError naming it).
  PolicyFactory(const PolicySpec& spec, const Scenario& scenario);

  const std::string& label() const { return spec_.text; }
  // The teacher-selection mode of the POMDP this policy acts in.
  Selection selection() const { return selection_; }
  bool reads_truth() const { return reads_truth_; }
  std::unique_ptr<Policy> make(const PolicyContext& ctx) const;

 private:
  PolicySpec spec_;
  Selection selection_ = Selection::Specific;
  bool reads_truth_ = false;
  std::function<std::unique_ptr<Policy>(const PolicyContext&)> build_;
};

std::vector<PolicyInfo> list_policies();

}  // namespace hublab
