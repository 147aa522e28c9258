// Where a scenario comes from, resolved in one place for every front end: a
// built-in preset's name, or the scenario itself as JSON (text, or a JSON
// value already parsed). The CLI adds files (it reads one and resolves its
// text); the session configuration and the wasm module pass names and JSON.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "scenario/scenario.h"
#include "scenario/validate.h"

namespace hublab {

// A preset's name or a scenario's JSON text, parsed and validated against
// `limits`. Throws ScenarioError naming the field ("scenario" for a name that
// is neither a preset nor JSON, with the list of presets).
Scenario resolve_scenario(const std::string& preset_or_json, const ValidationLimits& limits);
// A JSON value: a string (as above) or a scenario object. `field` names the
// value in errors about its type ("config.scenario").
Scenario resolve_scenario(const nlohmann::json& value, const ValidationLimits& limits, const std::string& field);

}  // namespace hublab
