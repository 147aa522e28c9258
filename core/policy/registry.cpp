#include "policy/registry.h"

#include <algorithm>

#include "policy/baselines.h"
#include "policy/naive.h"
#include "scenario/scenario_error.h"

namespace hublab {
namespace {

// A teacher given by 1-based index or by name.
int teacher_option(PolicyOptions& opts, const Scenario& sc, int fallback) {
  const std::string text = opts.get_text("teacher", "");
  if (text.empty()) return fallback;
  for (int m = 0; m < sc.num_teachers(); ++m)
    if (sc.teachers[static_cast<std::size_t>(m)].name == text) return m;
  const bool digits = std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (digits && text.size() < 9) {
    const int m = std::stoi(text);
    if (m >= 1 && m <= sc.num_teachers()) return m - 1;
  }
  throw ScenarioError(opts.field("teacher"), "\"" + text + "\" is neither a teacher name nor an index in [1, " +
                                                 std::to_string(sc.num_teachers()) + "]");
}

// The teacher of median rationality (the lower median): the paper's choice of
// "the intermediate of 3 teachers".
int median_beta_teacher(const Scenario& sc) {
  std::vector<int> order(static_cast<std::size_t>(sc.num_teachers()));
  for (int m = 0; m < sc.num_teachers(); ++m) order[static_cast<std::size_t>(m)] = m;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return sc.teachers[static_cast<std::size_t>(a)].beta < sc.teachers[static_cast<std::size_t>(b)].beta;
  });
  return order[(order.size() - 1) / 2];
}

}  // namespace

std::vector<PolicyInfo> list_policies() {
  return {
      {"random", "uniform over all actions, arms and teachers", "", false},
      {"random-arms", "uniform over the arms", "", false},
      {"naive", "Algorithm 1: explore at random for T steps, estimate once, then pull the estimated best arm",
       "T=50 exploration steps; teacher=<1-based index or name> (default: median beta); estimator=paper|original; "
       "eps=1e-6 clamp of P^; pool=0|1 emulates the original code's pooling across runs",
       false},
      {"oracle", "always pulls the true best arm (reads the true state)", "", true},
  };
}

PolicyFactory::PolicyFactory(const PolicySpec& spec, const Scenario& sc) : spec_(spec) {
  PolicyOptions opts(spec_);
  if (spec_.name == "random" || spec_.name == "random-arms") {
    const bool arms_only = spec_.name == "random-arms";
    build_ = [arms_only](const PolicyContext& ctx) { return std::make_unique<RandomPolicy>(ctx, arms_only); };
  } else if (spec_.name == "oracle") {
    reads_truth_ = true;
    build_ = [](const PolicyContext& ctx) { return std::make_unique<OraclePolicy>(ctx); };
  } else if (spec_.name == "naive") {
    NaiveOptions o;
    o.exploration_steps = opts.get_int("T", 50, 0, 100'000'000);
    o.teacher = teacher_option(opts, sc, median_beta_teacher(sc));
    if (!(sc.teachers[static_cast<std::size_t>(o.teacher)].beta > 0.0))
      throw ScenarioError(opts.field("teacher"), "teacher \"" + sc.teachers[static_cast<std::size_t>(o.teacher)].name +
                                                     "\" has beta 0: Algorithm 1 divides by beta");
    o.estimator = opts.get_choice("estimator", "paper", {"paper", "original"}) == "paper" ? NaiveEstimator::Paper
                                                                                      : NaiveEstimator::Original;
    o.eps = opts.get_double("eps", 1e-6, 1e-300, 0.49);
    o.pool = opts.get_bool("pool", false);
    reads_truth_ = o.pool;
    build_ = [o](const PolicyContext& ctx) { return std::make_unique<NaivePolicy>(ctx, o); };
  } else {
    std::string names;
    for (const auto& p : list_policies()) names += (names.empty() ? "" : ", ") + p.name;
    throw ScenarioError("policy", "unknown policy \"" + spec_.name + "\" (known: " + names + ")");
  }
  opts.finish();
}

std::unique_ptr<Policy> PolicyFactory::make(const PolicyContext& ctx) const { return build_(ctx); }

}  // namespace hublab
