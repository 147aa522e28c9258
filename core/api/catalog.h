// What a front end can ask before it opens an episode, as JSON: the presets,
// a scenario checked (with its size, or the error naming the field), the
// policies with their option schemas, the experiment suites. The CLI's list
// and validate commands print the same facts.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "experiment/series.h"
#include "scenario/scenario.h"
#include "scenario/validate.h"

namespace hublab {

// [{"name", "summary"}] of every preset.
nlohmann::ordered_json presets_json();

// The size of a valid scenario: items, arms, teachers, utility vectors,
// distributions per arm, tasks, and the exact belief's memory in bytes.
nlohmann::ordered_json scenario_facts(const Scenario& scenario);
// The same as one line: "3 items, 3 arms, 3 teachers, 27 utility vectors x 6 distributions per arm, 20 tasks".
std::string scenario_facts_text(const Scenario& scenario);

// Checks a scenario given as JSON text:
//   {"ok": true, "facts": {...}, "scenario": <the scenario, every field explicit>}
//   {"ok": false, "field": "teachers[0].beta", "reason": "...", "message": "teachers[0].beta: ..."}
// Never throws for bad input: every problem is reported.
nlohmann::ordered_json check_scenario_text(const std::string& text, const ValidationLimits& limits);

// Every policy: name, summary, reads_truth, options [{key, type, default,
// min, max, choices, help}] (min/max only where finite), for `scenario`.
nlohmann::ordered_json policies_json(const Scenario& scenario);

// [{"name", "summary", "policies"}] of every suite, for `scenario`.
nlohmann::ordered_json suites_json(const Scenario& scenario);

// A policy specification parsed by the core's grammar (policy/policy_options.h):
//   {"ok": true, "name", "options": [{"key", "value"}] in the order written, "text"}
//   {"ok": false, "field", "reason", "message"}
// Never throws for bad input. Only the grammar is checked: the policy and its
// options are checked when an episode opens.
nlohmann::ordered_json parse_spec_json(const std::string& text);
// The specification of {"name", "options": [{"key", "value"}]} (format_policy_spec),
// or {"ok": false, ...} as above: {"ok": true, "text"}.
nlohmann::ordered_json format_spec_json(const std::string& json_text);

// Every per-step series (experiment/series.h), in the table's order:
// [{"name", "type", "shape", "meaning", "in_trace", "trace_group"}], and with
// a layout each one's "width" in that model.
nlohmann::ordered_json series_json(const SeriesLayout* layout = nullptr);

}  // namespace hublab
