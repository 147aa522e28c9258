#include "cli/scenario_source.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "scenario/presets.h"
#include "scenario/scenario_error.h"
#include "scenario/scenario_json.h"
#include "scenario/scenario_source.h"

namespace hublab::cli {

std::string read_text_file(const std::string& path, const std::string& field) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw ScenarioError(field, "\"" + path + "\" is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(field, "cannot read \"" + path + "\"");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Scenario load_scenario(const std::string& name_or_path, const ValidationLimits& limits) {
  if (is_preset(name_or_path)) return resolve_scenario(name_or_path, limits);
  if (name_or_path.find('/') == std::string::npos && name_or_path.find(".json") == std::string::npos) {
    std::ifstream probe(name_or_path);
    if (!probe) throw ScenarioError("scenario", "\"" + name_or_path + "\" is neither a preset (see `hublab list`) nor a readable file");
  }
  try {
    return parse_scenario(read_text_file(name_or_path, "scenario"), limits);
  } catch (const ScenarioError& e) {
    if (e.field() == "scenario") throw;
    throw ScenarioError(name_or_path + ": " + e.field(), e.reason());
  }
}

}  // namespace hublab::cli
