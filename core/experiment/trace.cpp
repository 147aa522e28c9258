#include "experiment/trace.h"

#include <sstream>

namespace hublab {
namespace {

std::vector<double> to_vector(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

}  // namespace

nlohmann::ordered_json step_to_json(const HubModel& model, const StepTrace& s, const BeliefSummary& b) {
  nlohmann::ordered_json j{{"t", s.t},
                           {"action", s.action},
                           {"action_name", model.action_name(s.action)},
                           {"observation", model.observation_text(s.observation)},
                           {"reward", s.reward},
                           {"expected_reward", s.expected_reward},
                           {"belief_entropy", b.entropy},
                           {"belief_best_arm", b.best_arm}};
  if (s.observation.is_query())
    j["query"] = {{"pair", s.observation.pair}, {"label", s.observation.label}, {"teacher", s.observation.teacher}};
  else
    j["item"] = s.observation.item;
  j["mean_utility"] = to_vector(b.mean_utility);
  j["utility_sd"] = to_vector(b.utility_sd);
  j["arm_value_mean"] = to_vector(b.arm_value_mean);
  j["arm_value_sd"] = to_vector(b.arm_value_sd);
  j["arm_best_probability"] = to_vector(b.arm_best_probability);
  return j;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string trace_csv_header(const HubModel& model) {
  const auto& sc = model.scenario();
  std::string out = "t,action,observation,reward,expected_reward,belief_entropy,belief_best_arm";
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string chains here.
  const auto column = [&out](const char* prefix, const std::string& name) {
    std::string label = prefix;
    label += name;
    out += ',';
    out += csv_field(label);
  };
  for (const auto& item : sc.items) column("mean_utility:", item);
  for (const auto& arm : sc.arms) {
    column("arm_value_mean:", arm);
    column("arm_value_sd:", arm);
  }
  return out;
}

std::string trace_csv_row(const HubModel& model, const StepTrace& s, const BeliefSummary& b) {
  std::ostringstream out;
  out.precision(10);
  out << s.t << "," << csv_field(model.action_name(s.action)) << "," << csv_field(model.observation_text(s.observation)) << ","
      << s.reward << "," << s.expected_reward << "," << b.entropy << ","
      << csv_field(model.scenario().arms[static_cast<std::size_t>(b.best_arm)]);
  for (Eigen::Index i = 0; i < b.mean_utility.size(); ++i) out << "," << b.mean_utility[i];
  for (int k = 0; k < model.num_arms(); ++k) out << "," << b.arm_value_mean[k] << "," << b.arm_value_sd[k];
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
