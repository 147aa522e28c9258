// An episode's steps as text: the per-step trace of `hublab run` (CSV or JSON
// lines), and a policy's insight as JSON. Native and WebAssembly front ends
// write traces with these functions, so their formats cannot drift apart.
//
// A trace step is its time t, the action (index and name), the observation in
// words, then every series of experiment/series.h marked in_trace, in table
// order, read from one row of a SeriesLayout. JSON: a scalar series as a
// number, a wider one as an array, a series with a trace group nested in an
// object of that name ("query": {pair, label, teacher}), and a series shown
// only on pulls or only on queries left out on the other steps. CSV: one
// column per number ("mean_utility:Apple"), such cells left empty.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "experiment/series.h"

namespace hublab {

// Step t of a trace from its row of all series (SeriesLayout::fill).
nlohmann::ordered_json trace_step_json(const SeriesLayout& layout, int t, const std::vector<double>& row);

// The CSV trace: its header line and one row per step (no newline at the end).
std::string trace_csv_header(const SeriesLayout& layout);
std::string trace_csv_row(const SeriesLayout& layout, int t, const std::vector<double>& row);
// A CSV field, quoted when it holds a comma, a quote or a newline.
std::string csv_field(const std::string& text);

// A policy's insight as JSON, with action names beside the indices.
nlohmann::ordered_json insight_to_json(const HubModel& model, const PolicyInsight& insight);

}  // namespace hublab
