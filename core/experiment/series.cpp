#include "experiment/series.h"

#include <cstdio>
#include <stdexcept>

#include "belief/product_belief.h"
#include "policy/policy_options.h"
#include "scenario/scenario_error.h"

namespace hublab {
namespace {

void put(std::vector<double>& out, double x) { out.push_back(x); }
void put(std::vector<double>& out, const Eigen::VectorXd& v) { out.insert(out.end(), v.data(), v.data() + v.size()); }

const Observation kNoObservation;
const Observation& observation_of(const StepView& v) { return v.step ? v.step->observation : kNoObservation; }

// The table. Fill functions see the episode after the row's step; at t = 0
// (no step) a step's own quantities are -1 for indices and 0 for amounts.
const std::vector<SeriesSpec> kSeries = {
    {"action", SeriesType::Integer, SeriesShape::Scalar, "the action taken at step t (-1 at t = 0); traces show it with its name",
     false, TraceWhen::Always, nullptr, [](const StepView& v, std::vector<double>& out) { put(out, v.step ? v.step->action : -1); }},
    {"reward", SeriesType::Real, SeriesShape::Scalar, "what step t earned: the drawn item's utility, or minus the query's cost", true,
     TraceWhen::Always, nullptr, [](const StepView& v, std::vector<double>& out) { put(out, v.step ? v.step->reward : 0.0); }},
    {"expected_reward", SeriesType::Real, SeriesShape::Scalar,
     "the expected reward of step t: the pulled arm's true expected utility, or minus the query's cost", true, TraceWhen::Always,
     nullptr, [](const StepView& v, std::vector<double>& out) { put(out, v.step ? v.step->expected_reward : 0.0); }},
    {"belief_entropy", SeriesType::Real, SeriesShape::Scalar, "entropy of the agent's exact posterior over the joint state, in nats",
     true, TraceWhen::Always, nullptr, [](const StepView& v, std::vector<double>& out) { put(out, v.belief.entropy); }},
    {"belief_best_arm", SeriesType::Integer, SeriesShape::Scalar, "the arm of highest posterior mean value (the lowest on ties)", true,
     TraceWhen::Always, nullptr, [](const StepView& v, std::vector<double>& out) { put(out, v.belief.best_arm); }},
    {"pair", SeriesType::Integer, SeriesShape::Scalar, "a query's pair: its index in the query profile (-1 for a pull)", true,
     TraceWhen::OnQuery, "query", [](const StepView& v, std::vector<double>& out) { put(out, observation_of(v).pair); }},
    {"label", SeriesType::Integer, SeriesShape::Scalar, "a query's answer: 1 when the pair's second item was preferred, else 0 (-1 for a pull)",
     true, TraceWhen::OnQuery, "query", [](const StepView& v, std::vector<double>& out) { put(out, observation_of(v).label); }},
    {"teacher", SeriesType::Integer, SeriesShape::Scalar, "the teacher who answered a query (-1 for a pull)", true, TraceWhen::OnQuery,
     "query", [](const StepView& v, std::vector<double>& out) { put(out, observation_of(v).teacher); }},
    {"item", SeriesType::Integer, SeriesShape::Scalar, "the item a pull drew (-1 for a query)", true, TraceWhen::OnPull, nullptr,
     [](const StepView& v, std::vector<double>& out) { put(out, observation_of(v).item); }},
    {"mean_utility", SeriesType::Real, SeriesShape::PerItem, "posterior mean utility of each item", true, TraceWhen::Always, nullptr,
     [](const StepView& v, std::vector<double>& out) { put(out, v.belief.mean_utility); }},
    {"utility_sd", SeriesType::Real, SeriesShape::PerItem, "posterior standard deviation of each item's utility", true,
     TraceWhen::Always, nullptr, [](const StepView& v, std::vector<double>& out) { put(out, v.belief.utility_sd); }},
    {"arm_value_mean", SeriesType::Real, SeriesShape::PerArm, "posterior mean of each arm's expected utility E[u . d_k]", true,
     TraceWhen::Always, nullptr, [](const StepView& v, std::vector<double>& out) { put(out, v.belief.arm_value_mean); }},
    {"arm_value_sd", SeriesType::Real, SeriesShape::PerArm, "posterior standard deviation of each arm's expected utility", true,
     TraceWhen::Always, nullptr, [](const StepView& v, std::vector<double>& out) { put(out, v.belief.arm_value_sd); }},
    {"arm_best_probability", SeriesType::Real, SeriesShape::PerArm, "posterior probability that each arm is the best", true,
     TraceWhen::Always, nullptr, [](const StepView& v, std::vector<double>& out) { put(out, v.belief.arm_best_probability); }},
    {"discounted_return", SeriesType::Real, SeriesShape::Scalar,
     "sum over s <= t of gamma^s times the expected reward of step s (the paper's discounted return so far)", false,
     TraceWhen::Always, nullptr, [](const StepView& v, std::vector<double>& out) { put(out, v.episode.discounted_expected_return()); }},
    {"item_marginals", SeriesType::Real, SeriesShape::PerItemLevel, "posterior probability of each level of each item's utility",
     false, TraceWhen::Always, nullptr,
     [](const StepView& v, std::vector<double>& out) {
       for (const auto& m : v.belief.item_marginals) put(out, m);
     }},
    {"true_beta_probability", SeriesType::Real, SeriesShape::PerTeacher,
     "posterior probability of each teacher's true beta (1 when its beta is known)", true, TraceWhen::Always, nullptr,
     [](const StepView& v, std::vector<double>& out) {
       for (int m = 0; m < v.episode.model().num_teachers(); ++m) put(out, v.episode.true_beta_probability(m));
     }},
    {"beta_mean", SeriesType::Real, SeriesShape::PerTeacher, "posterior mean of each teacher's beta (its beta when known)", true,
     TraceWhen::Always, nullptr,
     [](const StepView& v, std::vector<double>& out) {
       for (int m = 0; m < v.episode.model().num_teachers(); ++m) put(out, v.episode.belief().mean_beta(m));
     }},
    {"code", SeriesType::Integer, SeriesShape::Scalar, "the step's code: k for a pull of arm k, K + m for a query answered by teacher m (-1 at t = 0)",
     false, TraceWhen::Always, nullptr,
     [](const StepView& v, std::vector<double>& out) {
       put(out, v.step ? step_code(v.episode.model(), v.step->action, v.step->observation) : -1);
     }},
    {"tree_queries", SeriesType::Integer, SeriesShape::Scalar, "simulations a planner ran to choose the action of step t (0 for other policies)",
     false, TraceWhen::Always, nullptr, [](const StepView& v, std::vector<double>& out) { put(out, v.step ? v.insight.tree_queries : 0); }},
};

}  // namespace

const std::vector<SeriesSpec>& series_table() { return kSeries; }

const SeriesSpec* find_series(std::string_view name) {
  for (const auto& s : kSeries)
    if (s.name == name) return &s;
  return nullptr;
}

const char* series_type_name(SeriesType type) { return type == SeriesType::Integer ? "integer" : "real"; }

const char* series_shape_name(SeriesShape shape) {
  switch (shape) {
    case SeriesShape::Scalar: return "scalar";
    case SeriesShape::PerItem: return "item";
    case SeriesShape::PerItemLevel: return "item_level";
    case SeriesShape::PerArm: return "arm";
    case SeriesShape::PerTeacher: return "teacher";
  }
  return "?";
}

namespace {
std::string scientific(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2g", x);
  return text;
}
}  // namespace

SeriesLayout::SeriesLayout(const HubModel& model) : model_(model) {
  const auto& grid = model.grid();
  // Every row sweeps the distributions in each utility vector's value order: sorted once here when it fits.
  value_order_ = ValueOrder::keep(grid);
  // Every row holds the exact best-arm probabilities, whose work grows as K^2 per tie group: a trace or session
  // whose every step would take seconds is refused here, before its first step, naming what is too large.
  const double work = ProductBelief::best_arm_probabilities_work(grid, value_order_.get());
  if (work > kMaxSeriesStepWork)
    throw ScenarioError("arms", std::to_string(grid.num_arms()) + " arms: each step of a trace would compute the exact best-arm probabilities, " +
                                    scientific(work) + " inner steps (arms^2 for each utility vector's group of tied values; at most " +
                                    scientific(kMaxSeriesStepWork) + ", about half a second); run it as an experiment (hublab experiment: no per-step "
                                    "trace), or with fewer arms or a coarser grid");
  int levels = 0;
  for (int i = 0; i < grid.num_items(); ++i) levels += static_cast<int>(grid.levels(i).size());
  for (const auto& s : kSeries) {
    const int w = s.shape == SeriesShape::Scalar         ? 1
                  : s.shape == SeriesShape::PerItem      ? grid.num_items()
                  : s.shape == SeriesShape::PerItemLevel ? levels
                  : s.shape == SeriesShape::PerArm       ? grid.num_arms()
                                                         : model.num_teachers();
    widths_.push_back(w);
    offsets_.push_back(row_width_);
    row_width_ += static_cast<std::size_t>(w);
  }
}

std::size_t SeriesLayout::index(std::string_view name) const {
  for (std::size_t i = 0; i < kSeries.size(); ++i)
    if (kSeries[i].name == name) return i;
  std::string list;
  for (const auto& s : kSeries) list += (list.empty() ? "" : ", ") + std::string(s.name);
  throw ScenarioError("series", "unknown series \"" + std::string(name) + "\" (known: " + list + ")");
}

std::string SeriesLayout::element_name(std::size_t series, int j) const {
  const auto& sc = model_.scenario();
  const auto at = static_cast<std::size_t>(j);
  switch (kSeries[series].shape) {
    case SeriesShape::Scalar: return kSeries[series].name;
    case SeriesShape::PerItem: return sc.items[at];
    case SeriesShape::PerArm: return sc.arms[at];
    case SeriesShape::PerTeacher: return sc.teachers[at].name;
    case SeriesShape::PerItemLevel:
      for (int i = 0; i < model_.grid().num_items(); ++i) {
        const auto& levels = model_.grid().levels(i);
        if (j < static_cast<int>(levels.size())) return sc.items[static_cast<std::size_t>(i)] + "=" + format_number(levels[static_cast<std::size_t>(j)]);
        j -= static_cast<int>(levels.size());
      }
  }
  return "?";
}

void SeriesLayout::fill(const Episode& episode, const StepTrace* step, std::vector<double>& row) const {
  const BeliefSummary belief = summarize_belief(episode.belief(), value_order_.get(), parallel_);
  const PolicyInsight insight = episode.inspect();
  fill(StepView{episode, step, belief, insight}, row);
}

int SeriesLayout::action_of(const std::vector<double>& row) const { return static_cast<int>(row[offset(index("action"))]); }

Observation SeriesLayout::observation_of(const std::vector<double>& row) const {
  const auto at = [&](const char* name) { return static_cast<int>(row[offset(index(name))]); };
  return {at("item"), at("pair"), at("label"), at("teacher")};
}

void SeriesLayout::fill(const StepView& view, std::vector<double>& row) const {
  row.clear();
  row.reserve(row_width_);
  for (std::size_t i = 0; i < kSeries.size(); ++i) {
    kSeries[i].fill(view, row);
    if (row.size() != offsets_[i] + static_cast<std::size_t>(widths_[i]))
      throw std::logic_error(std::string("series ") + kSeries[i].name + ": its fill wrote a row of the wrong width");
  }
}

}  // namespace hublab
