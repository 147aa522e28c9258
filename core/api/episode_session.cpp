#include "api/episode_session.h"

#include <algorithm>
#include <sstream>

#include "api/version.h"
#include "experiment/plan.h"
#include "experiment/trace.h"
#include "scenario/scenario_error.h"
#include "scenario/scenario_json.h"

namespace hublab {
namespace {

const std::vector<std::string> kIntegerSeries = {"action", "item", "pair", "label", "teacher", "code", "belief_best_arm", "tree_queries"};
const std::vector<std::string> kDoubleSeries = {"reward",        "expected_reward", "discounted_return", "entropy",
                                                "mean_utility",  "utility_sd",      "item_marginals",    "arm_value_mean",
                                                "arm_value_sd",  "arm_best_probability"};

void append(std::vector<double>& out, const Eigen::VectorXd& v) { out.insert(out.end(), v.data(), v.data() + v.size()); }

}  // namespace

EpisodeSession::EpisodeSession(const SessionConfig& c) {
  const PolicyFactory factory(parse_policy_spec(c.policy), c.scenario);
  model_ = std::make_shared<const HubModel>(c.scenario, factory.selection());
  policy_label_ = factory.label();
  episode_ = std::make_unique<Episode>(model_, factory, c.task, c.seed, c.run, c.steps);
  const auto reserve = static_cast<std::size_t>(std::min(c.steps, 100'000)) + 1;
  steps_.reserve(reserve);
  beliefs_.reserve(reserve);
  insights_.reserve(reserve);
  discounted_.reserve(reserve);
  StepTrace start;
  start.action = -1;
  steps_.push_back(start);
  discounted_.push_back(0.0);
  insights_.push_back(episode_->inspect());
  beliefs_.push_back(summarize_belief(episode_->belief()));
}

void EpisodeSession::remember() {
  const StepTrace& s = episode_->last();
  steps_.push_back(s);
  gamma_t_ *= model_->discount();  // gamma^t from t = 1, as the paper's returns
  discounted_.push_back(discounted_.back() + gamma_t_ * s.expected_reward);
  insights_.push_back(episode_->inspect());
  beliefs_.push_back(summarize_belief(episode_->belief()));
}

int EpisodeSession::advance(int n) {
  int taken = 0;
  while (taken < n && !episode_->done()) {
    episode_->step();
    remember();
    ++taken;
  }
  return taken;
}

const std::vector<std::string>& EpisodeSession::series_names() {
  static const std::vector<std::string> all = [] {
    std::vector<std::string> v = kIntegerSeries;
    v.insert(v.end(), kDoubleSeries.begin(), kDoubleSeries.end());
    return v;
  }();
  return all;
}

bool EpisodeSession::is_integer_series(const std::string& name) {
  return std::find(kIntegerSeries.begin(), kIntegerSeries.end(), name) != kIntegerSeries.end();
}

int EpisodeSession::series_width(const std::string& name) const {
  const auto& grid = model_->grid();
  if (name == "mean_utility" || name == "utility_sd") return grid.num_items();
  if (name == "item_marginals") {
    int w = 0;
    for (int i = 0; i < grid.num_items(); ++i) w += static_cast<int>(grid.levels(i).size());
    return w;
  }
  if (name == "arm_value_mean" || name == "arm_value_sd" || name == "arm_best_probability") return grid.num_arms();
  const auto& all = series_names();
  if (std::find(all.begin(), all.end(), name) == all.end()) {
    std::string list;
    for (const auto& n : all) list += (list.empty() ? "" : ", ") + n;
    throw ScenarioError("series", "unknown series \"" + name + "\" (known: " + list + ")");
  }
  return 1;
}

std::vector<int> EpisodeSession::integer_series(const std::string& name, int from, int to) const {
  series_width(name);
  if (!is_integer_series(name)) throw ScenarioError("series", "\"" + name + "\" holds doubles, not integers");
  to = std::min(to, t() + 1);
  if (from < 0 || from > to) throw ScenarioError("series", "bad range [" + std::to_string(from) + ", " + std::to_string(to) + ")");
  std::vector<int> out;
  out.reserve(static_cast<std::size_t>(to - from));
  for (int t = from; t < to; ++t) {
    const StepTrace& s = steps_[static_cast<std::size_t>(t)];
    const Observation& o = s.observation;
    const bool start = t == 0;
    int v = -1;
    if (name == "action") v = start ? -1 : s.action;
    else if (name == "item") v = o.item;
    else if (name == "pair") v = o.pair;
    else if (name == "label") v = o.label;
    else if (name == "teacher") v = o.teacher;
    else if (name == "code") v = start ? -1 : step_code(*model_, s.action, o);
    else if (name == "belief_best_arm") v = beliefs_[static_cast<std::size_t>(t)].best_arm;
    else if (name == "tree_queries") v = start ? 0 : insights_[static_cast<std::size_t>(t)].tree_queries;
    out.push_back(v);
  }
  return out;
}

std::vector<double> EpisodeSession::double_series(const std::string& name, int from, int to) const {
  const int width = series_width(name);
  if (is_integer_series(name)) throw ScenarioError("series", "\"" + name + "\" holds integers, not doubles");
  to = std::min(to, t() + 1);
  if (from < 0 || from > to) throw ScenarioError("series", "bad range [" + std::to_string(from) + ", " + std::to_string(to) + ")");
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(to - from) * static_cast<std::size_t>(width));
  for (int t = from; t < to; ++t) {
    const auto i = static_cast<std::size_t>(t);
    const BeliefSummary& b = beliefs_[i];
    if (name == "reward") out.push_back(steps_[i].reward);
    else if (name == "expected_reward") out.push_back(steps_[i].expected_reward);
    else if (name == "discounted_return") out.push_back(discounted_[i]);
    else if (name == "entropy") out.push_back(b.entropy);
    else if (name == "mean_utility") append(out, b.mean_utility);
    else if (name == "utility_sd") append(out, b.utility_sd);
    else if (name == "item_marginals") for (const auto& m : b.item_marginals) append(out, m);
    else if (name == "arm_value_mean") append(out, b.arm_value_mean);
    else if (name == "arm_value_sd") append(out, b.arm_value_sd);
    else if (name == "arm_best_probability") append(out, b.arm_best_probability);
  }
  return out;
}

void EpisodeSession::check_step(int t, const char* what) const {
  if (t < 1 || t > this->t())
    throw ScenarioError(what, "step " + std::to_string(t) + " is not in [1, " + std::to_string(this->t()) + "]");
}

nlohmann::ordered_json EpisodeSession::info() const {
  const auto& sc = model_->scenario();
  const auto& grid = model_->grid();
  const HubState& truth = episode_->truth();
  nlohmann::ordered_json actions = nlohmann::ordered_json::array();
  for (int a = 0; a < model_->num_actions(); ++a) actions.push_back(model_->action_name(a));
  std::vector<double> arm_values;
  for (int k = 0; k < grid.num_arms(); ++k) arm_values.push_back(grid.arm_value(truth, k));
  const Eigen::VectorXd u = grid.utilities().row(truth.utility).transpose();
  nlohmann::ordered_json levels = nlohmann::ordered_json::array();
  for (int i = 0; i < grid.num_items(); ++i) levels.push_back(grid.levels(i));
  return {{"hublab_version", kVersion},
          {"scenario", scenario_to_json(sc)},
          {"task", episode_->task().name},
          {"policy", policy_label_},
          {"selection", model_->selection() == Selection::Specific ? "specific" : "general"},
          {"steps", steps()},
          {"discount", model_->discount()},
          {"items", sc.items},
          {"arms", sc.arms},
          {"teachers", [&] {
             std::vector<std::string> names;
             for (const auto& teacher : sc.teachers) names.push_back(teacher.name);
             return names;
           }()},
          {"actions", actions},
          {"utility_levels", levels},
          {"truth", {{"utility", std::vector<double>(u.data(), u.data() + u.size())},
                     {"arm_values", arm_values},
                     {"best_arm", grid.best_arm(truth)}}}};
}

nlohmann::ordered_json EpisodeSession::insight(int t) const {
  check_step(t, "insight");
  return insight_to_json(*model_, insights_[static_cast<std::size_t>(t)]);
}

nlohmann::ordered_json EpisodeSession::events(int from, int to) const {
  to = std::min(to, t() + 1);
  if (from < 1 || from > to) throw ScenarioError("events", "bad range [" + std::to_string(from) + ", " + std::to_string(to) + ")");
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (int t = from; t < to; ++t) {
    const StepTrace& s = steps_[static_cast<std::size_t>(t)];
    out.push_back({{"t", t}, {"action", s.action}, {"action_name", model_->action_name(s.action)},
                   {"observation", model_->observation_text(s.observation)}, {"reward", s.reward}});
  }
  return out;
}

nlohmann::ordered_json EpisodeSession::step_json(int t) const {
  check_step(t, "step");
  return step_to_json(*model_, steps_[static_cast<std::size_t>(t)], beliefs_[static_cast<std::size_t>(t)]);
}

std::string EpisodeSession::trace_text(const std::string& format) const {
  if (format != "csv" && format != "jsonl") throw ScenarioError("format", "\"" + format + "\" is not one of: csv, jsonl");
  std::ostringstream out;
  if (format == "csv") out << trace_csv_header(*model_) << "\n";
  for (int t = 1; t <= this->t(); ++t) {
    const auto i = static_cast<std::size_t>(t);
    out << (format == "csv" ? trace_csv_row(*model_, steps_[i], beliefs_[i]) : step_to_json(*model_, steps_[i], beliefs_[i]).dump()) << "\n";
  }
  return out.str();
}

nlohmann::json EpisodeSession::record() const { return record_to_json(episode_->record()); }

}  // namespace hublab
