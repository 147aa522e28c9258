#include "api/session_config.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "policy/policy_options.h"
#include "scenario/scenario_error.h"
#include "scenario/scenario_source.h"
#include "scenario/strict_json.h"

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

EpisodeRequest parse_session_config(const std::string& text) {
  const json doc = parse_strict_json(text, "config", "config");
  if (!doc.is_object()) throw ScenarioError("config", "must be a JSON object");
  for (const auto& [key, value] : doc.items())
    if (key != "scenario" && key != "task" && key != "policy" && key != "seed" && key != "run" && key != "steps" &&
        key != "memory_limit_mib")
      throw ScenarioError("config." + key, "unknown key (known: scenario, task, policy, seed, run, steps, memory_limit_mib)");

  EpisodeRequest r;
  r.limits.memory_bytes = ValidationLimits::kBrowserMemoryBytes;
  if (doc.contains("memory_limit_mib")) {
    const json& v = doc.at("memory_limit_mib");
    if (!v.is_number() || !(v.get<double>() > 0.0) || !(v.get<double>() <= ValidationLimits::kMaxMemoryMiB))
      throw ScenarioError("config.memory_limit_mib", "must be a number in (0, " + format_number(ValidationLimits::kMaxMemoryMiB) + "]");
    r.limits.memory_bytes = static_cast<std::uint64_t>(v.get<double>() * 1024.0 * 1024.0);
  }
  if (!doc.contains("scenario")) throw ScenarioError("config.scenario", "missing: a preset name or a scenario object");
  r.scenario = resolve_scenario(doc.at("scenario"), r.limits, "config.scenario");
  r.task = text_field(doc, "task", "");
  r.task_field = "config.task";
  r.policy = text_field(doc, "policy", "random");
  r.seed = static_cast<std::uint64_t>(integer_field(doc, "seed", 1, 0, static_cast<double>(kMaxPortableSeed)));
  r.run = static_cast<int>(integer_field(doc, "run", 0, 0, kMaxRunIndex));
  r.steps = static_cast<int>(integer_field(doc, "steps", r.scenario.steps, 1, r.limits.max_steps));
  return r;
}

}  // namespace hublab
