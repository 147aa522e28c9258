// Built-in scenarios, addressed by name from the CLI and the web page.
//   fruit                 the paper's Figure 1: apples and bananas, two arms,
//                         a noisy and an expert teacher (values illustrative).
//   paper-recommendation  the paper's section 3 instance as its code ran it
//                         (PROTOCOL.md section 1), with the 20 tasks of its
//                         experiments named by their state ids.
//   covid-vaccine         section 4.1's vaccine trial, reconstructed (every
//                         value but the test costs is a documented assumption).
#pragma once

#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace hublab {

struct PresetInfo {
  std::string name;
  std::string summary;
};

std::vector<PresetInfo> list_presets();
bool is_preset(const std::string& name);
// The preset's JSON text (what `hublab show NAME` prints). Throws ScenarioError if unknown.
std::string preset_json(const std::string& name);
Scenario load_preset(const std::string& name);

// The 1-based state ids of the paper's 20 tasks, in the order of PROTOCOL.md.
const std::vector<int>& paper_task_ids();

}  // namespace hublab
