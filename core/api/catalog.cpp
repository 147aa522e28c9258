#include "api/catalog.h"

#include <algorithm>
#include <cmath>
#include <new>

#include "experiment/suites.h"
#include "registry/policy_registry.h"
#include "scenario/presets.h"
#include "scenario/scenario_error.h"
#include "scenario/scenario_json.h"
#include "scenario/strict_json.h"

namespace hublab {

namespace {

// What every check reports of bad input: {"ok": false, field, reason, message}.
nlohmann::ordered_json error_json(const ScenarioError& e) {
  return {{"ok", false}, {"field", e.field()}, {"reason", e.reason()}, {"message", e.what()}};
}

}  // namespace

nlohmann::ordered_json presets_json() {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const auto& p : list_presets()) out.push_back({{"name", p.name}, {"summary", p.summary}});
  return out;
}

nlohmann::ordered_json scenario_facts(const Scenario& sc) {
  // From the counts alone: building the grid's tables could need more memory than there is.
  const double utility_vectors = utility_vector_count(sc.utility_levels);
  const double distributions = sc.arm_distributions.empty() ? simplex_grid_size(sc.num_items(), sc.arm_resolution)
                                                            : static_cast<double>(sc.arm_distributions.size());
  // Counts as integers where a double holds them exactly (2^53), else as doubles.
  const auto count = [](double x) { return x <= 9007199254740992.0 ? nlohmann::ordered_json(static_cast<std::uint64_t>(x)) : nlohmann::ordered_json(x); };
  return {{"items", sc.num_items()},
          {"arms", sc.num_arms()},
          {"teachers", sc.num_teachers()},
          {"utility_vectors", count(utility_vectors)},
          {"beta_profiles", count(beta_profile_count(sc.teachers))},  // unknown teachers' candidate combinations (1: every beta known)
          {"distributions_per_arm", count(distributions)},
          {"tasks", sc.tasks.size()},
          {"belief_bytes", count(std::ceil(belief_memory_bytes(sc)))}};
}

std::string scenario_facts_text(const Scenario& sc) {
  const auto f = scenario_facts(sc);
  return f["items"].dump() + " items, " + f["arms"].dump() + " arms, " + f["teachers"].dump() + " teachers, " +
         f["utility_vectors"].dump() + " utility vectors" +
         (f["beta_profiles"] != 1 ? " x " + f["beta_profiles"].dump() + " combinations of the unknown betas" +
                                         (sc.prior.betas == BetaProfiles::Distinct ? " (those with two alike at prior 0)" : "")
                                   : std::string()) +
         " x " +
         f["distributions_per_arm"].dump() + " distributions per arm, " + f["tasks"].dump() + " tasks";
}

nlohmann::ordered_json check_scenario_text(const std::string& text, const ValidationLimits& limits) {
  try {
    const Scenario sc = parse_scenario(text, limits);
    return {{"ok", true}, {"facts", scenario_facts(sc)}, {"scenario", scenario_to_json(sc)}};
  } catch (const ScenarioError& e) {
    return error_json(e);
  } catch (const std::bad_alloc&) {
    const std::string reason = "out of memory while checking the scenario: the grid is too large for this machine";
    return {{"ok", false}, {"field", "grid"}, {"reason", reason}, {"message", "grid: " + reason}};
  }
}

nlohmann::ordered_json policies_json(const Scenario& sc) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const auto& p : list_policies(sc)) {
    nlohmann::ordered_json options = nlohmann::ordered_json::array();
    for (const auto& o : p.options) {
      nlohmann::ordered_json j{{"key", o.key}, {"type", option_type_name(o.type)}, {"default", o.default_text}};
      if (std::isfinite(o.min)) j["min"] = o.min;
      if (std::isfinite(o.max)) j["max"] = o.max;
      if (!o.choices.empty()) j["choices"] = o.choices;
      j["help"] = o.help;
      options.push_back(j);
    }
    out.push_back({{"name", p.name}, {"summary", p.summary}, {"reads_truth", p.reads_truth}, {"options", options}});
  }
  return out;
}

nlohmann::ordered_json suites_json(const Scenario& sc) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const auto& s : list_suites()) out.push_back({{"name", s.name}, {"summary", s.summary}, {"policies", suite_policies(sc, s.name)}});
  return out;
}

nlohmann::ordered_json parse_spec_json(const std::string& text) {
  try {
    const PolicySpec spec = parse_policy_spec(text);
    nlohmann::ordered_json options = nlohmann::ordered_json::array();
    for (const auto& key : spec.keys) options.push_back({{"key", key}, {"value", spec.options.at(key)}});
    return {{"ok", true}, {"name", spec.name}, {"options", options}, {"text", spec.text}};
  } catch (const ScenarioError& e) {
    return error_json(e);
  }
}

nlohmann::ordered_json format_spec_json(const std::string& json_text) {
  try {
    const nlohmann::json doc = parse_strict_json(json_text, "spec", "spec");
    if (!doc.is_object() || !doc.contains("name") || !doc["name"].is_string())
      throw ScenarioError("spec", "must be an object with a \"name\" string and \"options\": [{\"key\", \"value\"}]");
    std::vector<std::pair<std::string, std::string>> options;
    for (const auto& o : doc.value("options", nlohmann::json::array())) {
      if (!o.is_object() || !o.contains("key") || !o.contains("value") || !o["key"].is_string() || !o["value"].is_string())
        throw ScenarioError("spec.options", "each must be {\"key\": string, \"value\": string}");
      options.emplace_back(o["key"].get<std::string>(), o["value"].get<std::string>());
    }
    return {{"ok", true}, {"text", format_policy_spec(doc["name"].get<std::string>(), options)}};
  } catch (const ScenarioError& e) {
    return error_json(e);
  }
}

nlohmann::ordered_json series_json(const SeriesLayout* layout) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  const auto& table = series_table();
  for (std::size_t i = 0; i < table.size(); ++i) {
    const SeriesSpec& s = table[i];
    nlohmann::ordered_json j{{"name", s.name}, {"type", series_type_name(s.type)}, {"shape", series_shape_name(s.shape)}};
    if (layout) j["width"] = layout->width(i);
    j["meaning"] = s.meaning;
    j["in_trace"] = s.in_trace;
    j["trace_group"] = s.trace_group ? nlohmann::ordered_json(s.trace_group) : nlohmann::ordered_json(nullptr);
    out.push_back(j);
  }
  return out;
}

}  // namespace hublab
