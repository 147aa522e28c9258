#include "api/episode_session.h"

#include <algorithm>
#include <sstream>

#include "api/version.h"
#include "experiment/plan.h"
#include "experiment/run_memory.h"
#include "experiment/trace.h"
#include "scenario/scenario_error.h"
#include "scenario/scenario_json.h"

namespace hublab {
namespace {

const std::vector<std::string> kIntegerSeries = {"action", "item", "pair", "label", "teacher", "code", "belief_best_arm", "tree_queries"};
const std::vector<std::string> kDoubleSeries = {"reward",        "expected_reward", "discounted_return", "entropy",
                                                "mean_utility",  "utility_sd",      "item_marginals",    "arm_value_mean",
                                                "arm_value_sd",  "arm_best_probability", "true_beta_probability"};

void append(std::vector<double>& out, const Eigen::VectorXd& v) { out.insert(out.end(), v.data(), v.data() + v.size()); }

}  // namespace

// Column indices, in the order of kIntegerSeries and kDoubleSeries.
enum IntegerColumn { kAction, kItem, kPair, kLabel, kTeacher, kCode, kBestArm, kTreeQueries };
enum DoubleColumn { kReward, kExpected, kDiscounted, kEntropy, kMeanUtility, kUtilitySd, kMarginals, kArmMean, kArmSd, kArmBest, kTrueBeta };

EpisodeSession::EpisodeSession(const SessionConfig& c) {
  const PolicyFactory factory(parse_policy_spec(c.policy), c.scenario);
  check_run_memory(c.scenario, {&factory}, c.steps, 1, 0, c.limits);
  model_ = std::make_shared<const HubModel>(c.scenario, factory.selection());
  policy_label_ = factory.label();
  episode_ = std::make_unique<Episode>(model_, factory, c.task, c.seed, c.run, c.steps);
  const auto& grid = model_->grid();
  int levels = 0;
  for (int i = 0; i < grid.num_items(); ++i) levels += static_cast<int>(grid.levels(i).size());
  const std::vector<int> widths = {1,      1,      1, 1, grid.num_items(), grid.num_items(), levels, grid.num_arms(), grid.num_arms(), grid.num_arms(),
                                   model_->num_teachers()};
  for (int m = 0; m < model_->num_teachers(); ++m) true_beta_levels_.push_back(grid.beta_level_of(episode_->truth().utility, m));
  const auto reserve = static_cast<std::size_t>(std::min(c.steps, 100'000)) + 1;
  for (const auto& name : kIntegerSeries) integers_.push_back({name, 1, {}});
  for (std::size_t i = 0; i < kDoubleSeries.size(); ++i) doubles_.push_back({kDoubleSeries[i], widths[i], {}});
  for (auto& col : integers_) col.data.reserve(reserve);
  for (auto& col : doubles_) col.data.reserve(reserve * static_cast<std::size_t>(col.width));
  insights_.resize(static_cast<std::size_t>(std::min(c.steps, kKeptInsights - 1)) + 1);
  remember(nullptr);
}

void EpisodeSession::remember(const StepTrace* s) {
  const Observation none;
  const Observation& o = s ? s->observation : none;
  const PolicyInsight insight = episode_->inspect();
  const BeliefSummary b = summarize_belief(episode_->belief());
  const int ints[] = {s ? s->action : -1, o.item, o.pair, o.label, o.teacher, s ? step_code(*model_, s->action, o) : -1,
                      b.best_arm, s ? insight.tree_queries : 0};
  for (std::size_t i = 0; i < integers_.size(); ++i) integers_[i].data.push_back(ints[i]);
  double discounted = 0.0;
  if (s) {
    gamma_t_ *= model_->discount();  // gamma^t from t = 1, as the paper's returns
    discounted = doubles_[kDiscounted].data.back() + gamma_t_ * s->expected_reward;
  }
  doubles_[kReward].data.push_back(s ? s->reward : 0.0);
  doubles_[kExpected].data.push_back(s ? s->expected_reward : 0.0);
  doubles_[kDiscounted].data.push_back(discounted);
  doubles_[kEntropy].data.push_back(b.entropy);
  append(doubles_[kMeanUtility].data, b.mean_utility);
  append(doubles_[kUtilitySd].data, b.utility_sd);
  for (const auto& m : b.item_marginals) append(doubles_[kMarginals].data, m);
  append(doubles_[kArmMean].data, b.arm_value_mean);
  append(doubles_[kArmSd].data, b.arm_value_sd);
  append(doubles_[kArmBest].data, b.arm_best_probability);
  for (int m = 0; m < model_->num_teachers(); ++m)  // a known beta is certain (its marginal would sum weights to about 1)
    doubles_[kTrueBeta].data.push_back(model_->scenario().teachers[static_cast<std::size_t>(m)].beta_unknown()
                                           ? episode_->belief().beta_marginal(m)[true_beta_levels_[static_cast<std::size_t>(m)]]
                                           : 1.0);
  if (s) insights_[static_cast<std::size_t>(s->t) % insights_.size()] = insight;
}

int EpisodeSession::advance(int n) {
  int taken = 0;
  while (taken < n && !episode_->done()) {
    remember(&episode_->step());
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

const EpisodeSession::Column<int>* EpisodeSession::integer_column(const std::string& name) const {
  for (const auto& c : integers_)
    if (c.name == name) return &c;
  return nullptr;
}

const EpisodeSession::Column<double>* EpisodeSession::double_column(const std::string& name) const {
  for (const auto& c : doubles_)
    if (c.name == name) return &c;
  return nullptr;
}

int EpisodeSession::series_width(const std::string& name) const {
  if (const auto* c = integer_column(name)) return c->width;
  if (const auto* c = double_column(name)) return c->width;
  std::string list;
  for (const auto& n : series_names()) list += (list.empty() ? "" : ", ") + n;
  throw ScenarioError("series", "unknown series \"" + name + "\" (known: " + list + ")");
}

template <class T>
std::vector<T> EpisodeSession::rows(const Column<T>& column, int from, int to) {
  const int n = static_cast<int>(column.data.size()) / column.width;
  to = std::min(to, n);
  if (from < 0 || from > to) throw ScenarioError("series", "bad range [" + std::to_string(from) + ", " + std::to_string(to) + ")");
  const auto w = static_cast<std::size_t>(column.width);
  return std::vector<T>(column.data.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(from) * w),
                        column.data.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(to) * w));
}

std::vector<int> EpisodeSession::integer_series(const std::string& name, int from, int to) const {
  series_width(name);
  const auto* c = integer_column(name);
  if (!c) throw ScenarioError("series", "\"" + name + "\" holds doubles, not integers");
  return rows(*c, from, to);
}

std::vector<double> EpisodeSession::double_series(const std::string& name, int from, int to) const {
  series_width(name);
  const auto* c = double_column(name);
  if (!c) throw ScenarioError("series", "\"" + name + "\" holds integers, not doubles");
  return rows(*c, from, to);
}

StepTrace EpisodeSession::step_at(int t) const {
  const auto i = static_cast<std::size_t>(t);
  StepTrace s;
  s.t = t;
  s.action = integers_[kAction].data[i];
  s.observation = {integers_[kItem].data[i], integers_[kPair].data[i], integers_[kLabel].data[i], integers_[kTeacher].data[i]};
  s.reward = doubles_[kReward].data[i];
  s.expected_reward = doubles_[kExpected].data[i];
  return s;
}

BeliefSummary EpisodeSession::belief_at(int t) const {
  auto row = [&](DoubleColumn c) {
    const Column<double>& col = doubles_[static_cast<std::size_t>(c)];
    return Eigen::Map<const Eigen::VectorXd>(col.data.data() + static_cast<std::size_t>(t) * static_cast<std::size_t>(col.width), col.width);
  };
  BeliefSummary b;
  b.entropy = doubles_[kEntropy].data[static_cast<std::size_t>(t)];
  b.best_arm = integers_[kBestArm].data[static_cast<std::size_t>(t)];
  b.mean_utility = row(kMeanUtility);
  b.utility_sd = row(kUtilitySd);
  b.arm_value_mean = row(kArmMean);
  b.arm_value_sd = row(kArmSd);
  b.arm_best_probability = row(kArmBest);
  const Eigen::VectorXd all = row(kMarginals);
  Eigen::Index at = 0;
  for (int i = 0; i < model_->grid().num_items(); ++i) {
    const auto n = static_cast<Eigen::Index>(model_->grid().levels(i).size());
    b.item_marginals.push_back(all.segment(at, n));
    at += n;
  }
  return b;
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
          {"beta_candidates", [&] {  // per teacher: the betas the agent weighs, empty when its beta is known
             nlohmann::ordered_json all = nlohmann::ordered_json::array();
             for (const auto& teacher : sc.teachers) all.push_back(teacher.beta_candidates);
             return all;
           }()},
          {"actions", actions},
          {"utility_levels", levels},
          {"truth", {{"utility", std::vector<double>(u.data(), u.data() + u.size())},
                     {"arm_values", arm_values},
                     {"best_arm", grid.best_arm(truth)},
                     {"betas", [&] {
                        std::vector<double> betas;
                        for (int m = 0; m < model_->num_teachers(); ++m) betas.push_back(grid.teacher_beta(truth.utility, m));
                        return betas;
                      }()}}}};
}

nlohmann::ordered_json EpisodeSession::insight(int t) const {
  check_step(t, "insight");
  if (t <= this->t() - static_cast<int>(insights_.size()))
    throw ScenarioError("insight", "step " + std::to_string(t) + " is older than the last " + std::to_string(insights_.size()) +
                                       " steps, whose insight is kept");
  return insight_to_json(*model_, insights_[static_cast<std::size_t>(t) % insights_.size()]);
}

nlohmann::ordered_json EpisodeSession::events(int from, int to) const {
  to = std::min(to, t() + 1);
  if (from < 1 || from > to) throw ScenarioError("events", "bad range [" + std::to_string(from) + ", " + std::to_string(to) + ")");
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (int t = from; t < to; ++t) {
    const StepTrace s = step_at(t);
    out.push_back({{"t", t}, {"action", s.action}, {"action_name", model_->action_name(s.action)},
                   {"observation", model_->observation_text(s.observation)}, {"reward", s.reward}});
  }
  return out;
}

nlohmann::ordered_json EpisodeSession::step_json(int t) const {
  check_step(t, "step");
  return step_to_json(*model_, step_at(t), belief_at(t));
}

std::string EpisodeSession::trace_text(const std::string& format) const {
  if (format != "csv" && format != "jsonl") throw ScenarioError("format", "\"" + format + "\" is not one of: csv, jsonl");
  std::ostringstream out;
  if (format == "csv") out << trace_csv_header(*model_) << "\n";
  for (int t = 1; t <= this->t(); ++t) {
    const StepTrace s = step_at(t);
    const BeliefSummary b = belief_at(t);
    out << (format == "csv" ? trace_csv_row(*model_, s, b) : step_to_json(*model_, s, b).dump()) << "\n";
  }
  return out.str();
}

nlohmann::json EpisodeSession::record() const { return record_to_json(episode_->record()); }

}  // namespace hublab
