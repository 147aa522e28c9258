#include "api/episode_session.h"

#include <algorithm>
#include <sstream>

#include "api/catalog.h"
#include "api/version.h"
#include "experiment/record_json.h"
#include "experiment/trace.h"
#include "scenario/scenario_error.h"
#include "scenario/scenario_json.h"

namespace hublab {

EpisodeSession::EpisodeSession(const EpisodeRequest& request) {
  OpenedEpisode opened = open_episode(request);
  model_ = std::move(opened.model);
  episode_ = std::move(opened.episode);
  layout_ = std::make_unique<SeriesLayout>(*model_);
  const auto reserve = static_cast<std::size_t>(std::min(steps(), 100'000)) + 1;
  columns_.resize(layout_->size());
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    const auto n = reserve * static_cast<std::size_t>(layout_->width(i));
    if (series_table()[i].type == SeriesType::Integer) columns_[i].integers.reserve(n);
    else columns_[i].reals.reserve(n);
  }
  insights_.resize(static_cast<std::size_t>(std::min(steps(), kKeptInsights - 1)) + 1);
  remember(nullptr);
}

void EpisodeSession::remember(const StepTrace* s) {
  const PolicyInsight insight = episode_->inspect();
  const BeliefSummary belief = summarize_belief(episode_->belief(), layout_->value_order(), layout_->parallel());
  layout_->fill(StepView{*episode_, s, belief, insight}, row_);
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    const auto from = row_.begin() + static_cast<std::ptrdiff_t>(layout_->offset(i));
    const auto to = from + layout_->width(i);
    if (series_table()[i].type == SeriesType::Integer)
      for (auto x = from; x != to; ++x) columns_[i].integers.push_back(static_cast<int>(*x));
    else
      columns_[i].reals.insert(columns_[i].reals.end(), from, to);
  }
  if (s) insights_[static_cast<std::size_t>(s->t) % insights_.size()] = insight;
}

void EpisodeSession::set_parallel(ParallelFor parallel) { layout_->set_parallel(std::move(parallel)); }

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
    std::vector<std::string> v;
    for (const auto& s : series_table()) v.emplace_back(s.name);
    return v;
  }();
  return all;
}

bool EpisodeSession::is_integer_series(const std::string& name) {
  const SeriesSpec* s = find_series(name);
  return s && s->type == SeriesType::Integer;
}

int EpisodeSession::series_width(const std::string& name) const { return layout_->width(layout_->index(name)); }

template <class T>
std::vector<T> EpisodeSession::rows(const std::vector<T>& data, std::size_t series, int from, int to) const {
  const auto w = static_cast<std::size_t>(layout_->width(series));
  to = std::min(to, t() + 1);
  if (from < 0 || from > to) throw ScenarioError("series", "bad range [" + std::to_string(from) + ", " + std::to_string(to) + ")");
  return std::vector<T>(data.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(from) * w),
                        data.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(to) * w));
}

std::vector<int> EpisodeSession::integer_series(const std::string& name, int from, int to) const {
  const std::size_t i = layout_->index(name);
  if (series_table()[i].type != SeriesType::Integer) throw ScenarioError("series", "\"" + name + "\" holds doubles, not integers");
  return rows(columns_[i].integers, i, from, to);
}

std::vector<double> EpisodeSession::double_series(const std::string& name, int from, int to) const {
  const std::size_t i = layout_->index(name);
  if (series_table()[i].type != SeriesType::Real) throw ScenarioError("series", "\"" + name + "\" holds integers, not doubles");
  return rows(columns_[i].reals, i, from, to);
}

std::vector<double> EpisodeSession::row_at(int t) const {
  std::vector<double> row;
  row.reserve(layout_->row_width());
  const auto at = static_cast<std::size_t>(t);
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    const auto w = static_cast<std::size_t>(layout_->width(i));
    for (std::size_t j = at * w; j < (at + 1) * w; ++j)
      row.push_back(series_table()[i].type == SeriesType::Integer ? columns_[i].integers[j] : columns_[i].reals[j]);
  }
  return row;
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
          {"policy", episode_->policy_label()},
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
          {"series", series_json(layout_.get())},
          {"utility_levels", levels},
          {"truth", {{"utility", std::vector<double>(u.data(), u.data() + u.size())},
                     {"arms", [&] {  // each arm's distribution over the items (the world, also when the task is a state index)
                        nlohmann::ordered_json arms = nlohmann::ordered_json::array();
                        for (const std::uint32_t d : truth.arms) {
                          const auto row = grid.distributions().row(static_cast<Eigen::Index>(d));
                          arms.push_back(std::vector<double>(row.data(), row.data() + row.size()));
                        }
                        return arms;
                      }()},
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
  const auto& rewards = columns_[layout_->index("reward")].reals;
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (int t = from; t < to; ++t) {
    const std::vector<double> row = row_at(t);
    const int action = layout_->action_of(row);
    out.push_back({{"t", t}, {"action", action}, {"action_name", model_->action_name(action)},
                   {"observation", model_->observation_text(layout_->observation_of(row))}, {"reward", rewards[static_cast<std::size_t>(t)]}});
  }
  return out;
}

nlohmann::ordered_json EpisodeSession::step_json(int t) const {
  check_step(t, "step");
  return trace_step_json(*layout_, t, row_at(t));
}

std::string EpisodeSession::trace_text(const std::string& format) const {
  if (format != "csv" && format != "jsonl") throw ScenarioError("format", "\"" + format + "\" is not one of: csv, jsonl");
  std::ostringstream out;
  if (format == "csv") out << trace_csv_header(*layout_) << "\n";
  for (int t = 1; t <= this->t(); ++t) {
    const std::vector<double> row = row_at(t);
    out << (format == "csv" ? trace_csv_row(*layout_, t, row) : trace_step_json(*layout_, t, row).dump()) << "\n";
  }
  return out.str();
}

nlohmann::json EpisodeSession::record() const { return record_to_json(episode_->record()); }

}  // namespace hublab
