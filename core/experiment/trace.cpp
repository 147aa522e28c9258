#include "experiment/trace.h"

#include <sstream>

namespace hublab {
namespace {

// Whether a traced series has a value at a step of this kind.
bool shown(const SeriesSpec& s, bool query) {
  return s.when == TraceWhen::Always || (s.when == TraceWhen::OnQuery) == query;
}

nlohmann::ordered_json value_json(const SeriesLayout& layout, std::size_t i, const std::vector<double>& row) {
  const SeriesSpec& s = series_table()[i];
  const double* v = row.data() + layout.offset(i);
  const int w = layout.width(i);
  const auto one = [&](double x) { return s.type == SeriesType::Integer ? nlohmann::ordered_json(static_cast<int>(x)) : nlohmann::ordered_json(x); };
  if (s.shape == SeriesShape::Scalar) return one(v[0]);
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (int j = 0; j < w; ++j) out.push_back(one(v[j]));
  return out;
}

}  // namespace

nlohmann::ordered_json trace_step_json(const SeriesLayout& layout, int t, const std::vector<double>& row) {
  const HubModel& model = layout.model();
  const int action = layout.action_of(row);
  const Observation observation = layout.observation_of(row);
  const bool query = observation.is_query();
  nlohmann::ordered_json j{{"t", t},
                           {"action", action},
                           {"action_name", model.action_name(action)},
                           {"observation", model.observation_text(observation)}};
  for (std::size_t i = 0; i < layout.size(); ++i) {
    const SeriesSpec& s = series_table()[i];
    if (!s.in_trace || !shown(s, query)) continue;
    if (s.trace_group) j[s.trace_group][s.name] = value_json(layout, i, row);
    else j[s.name] = value_json(layout, i, row);
  }
  return j;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string trace_csv_header(const SeriesLayout& layout) {
  std::string out = "t,action,observation";
  for (std::size_t i = 0; i < layout.size(); ++i) {
    const SeriesSpec& s = series_table()[i];
    if (!s.in_trace) continue;
    for (int j = 0; j < layout.width(i); ++j) {
      // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string chains here.
      std::string label = s.name;
      if (s.shape != SeriesShape::Scalar) {
        label += ':';
        label += layout.element_name(i, j);
      }
      out += ',';
      out += csv_field(label);
    }
  }
  return out;
}

std::string trace_csv_row(const SeriesLayout& layout, int t, const std::vector<double>& row) {
  const HubModel& model = layout.model();
  const int action = layout.action_of(row);
  const Observation observation = layout.observation_of(row);
  const bool query = observation.is_query();
  std::ostringstream out;
  out.precision(10);
  out << t << "," << csv_field(model.action_name(action)) << "," << csv_field(model.observation_text(observation));
  for (std::size_t i = 0; i < layout.size(); ++i) {
    const SeriesSpec& s = series_table()[i];
    if (!s.in_trace) continue;
    const double* v = row.data() + layout.offset(i);
    for (int j = 0; j < layout.width(i); ++j) {
      out << ",";
      if (!shown(s, query)) continue;
      if (s.type == SeriesType::Integer) out << static_cast<int>(v[j]);
      else out << v[j];
    }
  }
  return out.str();
}

nlohmann::ordered_json insight_to_json(const HubModel& model, const PolicyInsight& in) {
  nlohmann::ordered_json actions = nlohmann::ordered_json::array();
  for (const auto& a : in.actions) {
    nlohmann::ordered_json j{{"action", a.action}, {"action_name", model.action_name(a.action)}, {"value", a.value}};
    if (a.visits >= 0) j["visits"] = a.visits;
    actions.push_back(j);
  }
  nlohmann::ordered_json j{{"kind", in.kind}, {"summary", in.summary}, {"actions", actions}};
  if (in.kind == "planner") {
    nlohmann::ordered_json path = nlohmann::ordered_json::array();
    for (int a : in.best_path) path.push_back({{"action", a}, {"action_name", model.action_name(a)}});
    j["best_path"] = path;
    j["tree_queries"] = in.tree_queries;
    j["observation_nodes"] = in.observation_nodes;
    j["action_nodes"] = in.action_nodes;
  }
  return j;
}

}  // namespace hublab
