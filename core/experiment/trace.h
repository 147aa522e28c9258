// An episode's steps as text: the per-step trace of `hublab run` (CSV or JSON
// lines), and a policy's insight as JSON. Native and WebAssembly front ends
// write traces with these functions, so their formats cannot drift apart.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "belief/belief_summary.h"
#include "experiment/episode.h"

namespace hublab {

// One step as a JSON object: t, action (index and name), observation (in words
// and as indices), reward, expected reward, and the belief after the step:
// entropy, best arm, mean utilities, arm value means and sds, and the
// probability that each arm is best.
nlohmann::ordered_json step_to_json(const HubModel& model, const StepTrace& step, const BeliefSummary& belief);

// The CSV trace: its header line and one row per step (no newline at the end).
std::string trace_csv_header(const HubModel& model);
std::string trace_csv_row(const HubModel& model, const StepTrace& step, const BeliefSummary& belief);
// A CSV field, quoted when it holds a comma, a quote or a newline.
std::string csv_field(const std::string& text);

// A policy's insight as JSON, with action names beside the indices.
nlohmann::ordered_json insight_to_json(const HubModel& model, const PolicyInsight& insight);

}  // namespace hublab
