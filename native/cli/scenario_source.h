// Where the CLI gets a scenario: a built-in preset's name or a JSON file's path.
#pragma once

#include <string>

#include "scenario/scenario.h"
#include "scenario/validate.h"

namespace hublab::cli {

// Throws ScenarioError: unknown preset, unreadable file, or invalid content.
Scenario load_scenario(const std::string& name_or_path, const ValidationLimits& limits);

}  // namespace hublab::cli
