// The JSON scenario format (docs/SCENARIO_FORMAT.md): reading and writing.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "scenario/scenario.h"
#include "scenario/validate.h"

namespace hublab {

// Parses and validates a scenario. Throws ScenarioError naming the field on
// malformed JSON, a wrong type, an unknown key or any check of validate_scenario.
Scenario parse_scenario(const std::string& text, const ValidationLimits& limits = {});
Scenario scenario_from_json(const nlohmann::json& doc, const ValidationLimits& limits = {});

// The scenario as JSON, every field explicit (defaults filled in). Reading the
// result back gives the same scenario.
nlohmann::json scenario_to_json(const Scenario& scenario);

}  // namespace hublab
