#include "scenario/presets.h"

#include "scenario/grid.h"
#include "scenario/scenario_error.h"
#include "scenario/scenario_json.h"

namespace hublab {
namespace {

// Figure 1 of the paper: the first arm yields mostly apples, the second mostly
// bananas; apples are worth 8 and bananas 2. The teachers' beta and costs are
// not given in the paper; these values make the expert worth asking once.
constexpr const char* kFruit = R"({
  "name": "fruit",
  "description": "The paper's Figure 1: apples and bananas, two arms, a noisy and an expert teacher.",
  "items": ["apple", "banana"],
  "arms": ["orchard", "market"],
  "teachers": [
    {"name": "noisy", "beta": 0.2, "cost": 0.2},
    {"name": "expert", "beta": 5.0, "cost": 1.0}
  ],
  "discount": 0.99,
  "steps": 200,
  "grid": {"utility_levels": [2, 5, 8], "arm_resolution": 4},
  "truth": {"name": "figure-1", "utility": [8, 2], "arms": [[0.75, 0.25], [0.25, 0.75]]}
})";

// PROTOCOL.md section 1. Tasks are added in code, decoded from their ids.
constexpr const char* kPaperRecommendation = R"({
  "name": "paper-recommendation",
  "description": "The paper's paper-recommendation HUB (section 3) as its experiments ran it: 3 paper types, 3 conferences, professors with beta 0, 0.01 and 50 and no query cost.",
  "items": ["Application", "Benchmark", "Theory"],
  "arms": ["ICLR", "ICML", "AAAI"],
  "teachers": [
    {"name": "Professor 1", "beta": 0.0, "cost": 0.0},
    {"name": "Professor 2", "beta": 0.01, "cost": 0.0},
    {"name": "Professor 3", "beta": 50.0, "cost": 0.0}
  ],
  "discount": 0.99,
  "steps": 1000,
  "query_profile": "uniform",
  "grid": {"utility_levels": [-2, 3, 8], "arm_resolution": 2},
  "prior": {"utility": "uniform", "arms": "uniform"}
})";

std::string paper_recommendation_json() {
  Scenario base = parse_scenario(kPaperRecommendation);
  const HypothesisGrid grid(base);
  for (int id : paper_task_ids()) base.tasks.push_back(grid.task_of(grid.state_from_index(static_cast<std::uint64_t>(id)), std::to_string(id)));
  return scenario_to_json(base).dump(2);
}

}  // namespace

const std::vector<int>& paper_task_ids() {
  static const std::vector<int> ids = {1217, 1226, 1235, 1245, 4586, 4589, 4629, 4638, 4641, 1572,
                                       1712, 3191, 3204, 3437, 3446, 3514, 3526, 3616, 4151, 4426};
  return ids;
}

std::vector<PresetInfo> list_presets() {
  return {{"fruit", "the paper's Figure 1: apples and bananas, two arms, a noisy and an expert teacher"},
          {"paper-recommendation", "the paper's main instance with its 20 tasks (PROTOCOL.md section 1)"}};
}

bool is_preset(const std::string& name) { return name == "fruit" || name == "paper-recommendation"; }

std::string preset_json(const std::string& name) {
  if (name == "fruit") return kFruit;
  if (name == "paper-recommendation") return paper_recommendation_json();
  throw ScenarioError("scenario", "unknown preset \"" + name + "\" (see `hublab list`)");
}

Scenario load_preset(const std::string& name) { return parse_scenario(preset_json(name)); }

}  // namespace hublab
