#include "api/session_config.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "policy/policy_options.h"
#include "scenario/presets.h"
#include "scenario/scenario_error.h"
#include "scenario/scenario_json.h"
#include "scenario/strict_json.h"
#include "scenario/task_select.h"

namespace hublab {
namespace {

using nlohmann::json;

// An integer field in [min, max]; JSON numbers with a fraction are refused.
double integer_field(const json& doc, const std::string& key, double fallback, double min, double max) {
  if (!doc.contains(key)) return fallback;
  const json& v = doc.at(key);
  const std::string field = "config." + key;
  if (!v.is_number()) throw ScenarioError(field, "must be a number, not " + std::string(v.type_name()));
  const double x = v.get<double>();
  if (!std::isfinite(x) || x != std::floor(x)) throw ScenarioError(field, "must be an integer");
  if (x < min || x > max)
    throw ScenarioError(field, "must lie in [" + format_number(min) + ", " + format_number(max) + "]");
  return x;
}

std::string text_field(const json& doc, const std::string& key, const std::string& fallback) {
  if (!doc.contains(key)) return fallback;
  const json& v = doc.at(key);
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return v.dump();  // a task given as a number
  throw ScenarioError("config." + key, "must be a string, not " + std::string(v.type_name()));
}

}  // namespace

SessionConfig parse_session_config(const std::string& text) {
  const json doc = parse_strict_json(text, "config", "config");
  if (!doc.is_object()) throw ScenarioError("config", "must be a JSON object");
  for (const auto& [key, value] : doc.items())
    if (key != "scenario" && key != "task" && key != "policy" && key != "seed" && key != "run" && key != "steps" &&
        key != "memory_limit_mib")
      throw ScenarioError("config." + key, "unknown key (known: scenario, task, policy, seed, run, steps, memory_limit_mib)");

  ValidationLimits limits;
  if (doc.contains("memory_limit_mib")) {
    const json& v = doc.at("memory_limit_mib");
    if (!v.is_number() || !(v.get<double>() > 0.0) || !(v.get<double>() <= 1024.0 * 1024.0))
      throw ScenarioError("config.memory_limit_mib", "must be a number in (0, 1048576]");
    limits.memory_bytes = static_cast<std::uint64_t>(v.get<double>() * 1024.0 * 1024.0);
  } else {
    limits.memory_bytes = std::uint64_t(1) << 30;  // a browser tab cannot hold much more
  }

  SessionConfig c;
  c.limits = limits;
  if (!doc.contains("scenario")) throw ScenarioError("config.scenario", "missing: a preset name or a scenario object");
  const json& sc = doc.at("scenario");
  if (sc.is_string()) {
    c.scenario = load_preset(sc.get<std::string>());
    validate_scenario(c.scenario, limits);
  } else if (sc.is_object()) {
    c.scenario = scenario_from_json(sc, limits);
  } else {
    throw ScenarioError("config.scenario", "must be a preset name or a scenario object, not " + std::string(sc.type_name()));
  }
  const std::string task = text_field(doc, "task", "");
  if (task.empty()) {
    if (c.scenario.tasks.empty()) throw ScenarioError("config.task", "the scenario lists no tasks: give a 1-based state index");
    c.task = c.scenario.tasks.front();
  } else {
    try {
      c.task = select_tasks(c.scenario, {task}).front();
    } catch (const ScenarioError& e) {
      throw ScenarioError("config.task", e.reason());
    }
  }
  c.policy = text_field(doc, "policy", "random");
  c.seed = static_cast<std::uint64_t>(integer_field(doc, "seed", 1, 0, static_cast<double>(kMaxPortableSeed)));
  c.run = static_cast<int>(integer_field(doc, "run", 0, 0, 1e9));
  c.steps = static_cast<int>(integer_field(doc, "steps", c.scenario.steps, 1, limits.max_steps));
  return c;
}

}  // namespace hublab
