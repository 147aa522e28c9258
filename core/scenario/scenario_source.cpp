#include "scenario/scenario_source.h"

#include "scenario/presets.h"
#include "scenario/scenario_error.h"
#include "scenario/scenario_json.h"

namespace hublab {

Scenario resolve_scenario(const std::string& text, const ValidationLimits& limits) {
  if (is_preset(text)) return parse_scenario(preset_json(text), limits);
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || text[first] != '{') return load_preset(text);  // its error lists the presets
  return parse_scenario(text, limits);
}

Scenario resolve_scenario(const nlohmann::json& value, const ValidationLimits& limits, const std::string& field) {
  if (value.is_string()) return resolve_scenario(value.get<std::string>(), limits);
  if (value.is_object()) return scenario_from_json(value, limits);
  throw ScenarioError(field, "must be a preset name or a scenario object, not " + std::string(value.type_name()));
}

}  // namespace hublab
