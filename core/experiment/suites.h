// The named policy lists of `hublab experiment --suite` (and the web page's
// presets of a race): which algorithms a study compares.
#pragma once

#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace hublab {

struct SuiteInfo {
  std::string name;
  std::string summary;
};

// main, baselines, selection, rollouts, unknown-teachers (whose experiment
// runs in four variants: native/cli's experiment command).
std::vector<SuiteInfo> list_suites();

// The policy specifications of `suite` for `scenario` (on paper-recommendation
// naive asks teacher 2, as the paper did). Throws ScenarioError (field
// "--suite") for an unknown suite.
std::vector<std::string> suite_policies(const Scenario& scenario, const std::string& suite);

}  // namespace hublab
