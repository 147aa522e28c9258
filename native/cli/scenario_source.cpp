#include "cli/scenario_source.h"

#include <filesystem>

#include "runner/checked_paths.h"
#include "scenario/presets.h"
#include "scenario/scenario_error.h"
#include "scenario/scenario_json.h"
#include "scenario/scenario_source.h"

namespace hublab::cli {

Scenario load_scenario(const std::string& name_or_path, const ValidationLimits& limits) {
  if (is_preset(name_or_path)) return resolve_scenario(name_or_path, limits);
  if (name_or_path.find('/') == std::string::npos && name_or_path.find(".json") == std::string::npos) {
    std::error_code ec;  // never opened here: opening a FIFO would block
    if (!std::filesystem::exists(name_or_path, ec)) throw ScenarioError("scenario", "\"" + name_or_path + "\" is neither a preset (see `hublab list`) nor a readable file");
  }
  try {
    return parse_scenario(read_regular_file(name_or_path, "scenario"), limits);
  } catch (const ScenarioError& e) {
    if (e.field() == "scenario") throw;
    throw ScenarioError(name_or_path + ": " + e.field(), e.reason());
  }
}

}  // namespace hublab::cli
