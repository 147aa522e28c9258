#include "policy/registry.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ats/ats_policy.h"
#include "policy/baselines.h"
#include "policy/myopic.h"
#include "policy/naive.h"
#include "scenario/scenario_error.h"

namespace hublab {
namespace {

constexpr const char* kAtsHelp =
    "queries=1000 tree queries per step; depth=4; c=1 UCB constant; k_action=10, alpha_action=0.5, k_obs=10, "
    "alpha_obs=0.5 progressive widening; criterion=maxq|maxtries; rollout=best-arm|best-arm-particle|random-arm|"
    "random-action|posterior (best-arm: best under the exact posterior of the leaf; best-arm-particle: the original "
    "code's clairvoyant reading); gamma=<planning discount, default the scenario's>; reuse=0|1 tree reuse; "
    "max_nodes=200000 memory budget; time=<seconds per step, needs the native clock; not reproducible>; "
    "depth_limit_value=0|1; exact_rewards=0|1 tree rewards from each node's exact posterior; backup=sampled|expected (expected: children weighted by exact observation probabilities); expand_all=0|1 create every observation child at once (with backup=expected)";
// ats-posterior's defaults, chosen on the paper's instance (20 tasks x 10 runs,
// docs/REPRODUCTION.md): its values are on the scale of the whole remaining
// episode, so the exploration constant is larger than the paper's c = 1; with
// expected backups half the queries and tree reuse lose nothing measurable.
constexpr double kPosteriorUcb = 5.0;
constexpr int kPosteriorQueries = 500;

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

// The options shared by the ATS family; `leaf` is the default leaf estimator.
AtsOptions ats_options(PolicyOptions& opts, LeafKind leaf, double ucb_c, int queries, bool reuse) {
  AtsOptions o;
  auto& s = o.search;
  s.tree_queries = opts.get_int("queries", queries, 1, 100'000'000);
  s.max_depth = opts.get_int("depth", 4, 1, 100'000);
  s.ucb_c = opts.get_double("c", ucb_c, 0.0, 1e12);
  s.k_action = opts.get_double("k_action", 10.0, 0.0, 1e12);
  s.alpha_action = opts.get_double("alpha_action", 0.5, 0.0, 1.0);
  s.k_observation = opts.get_double("k_obs", 10.0, 0.0, 1e12);
  s.alpha_observation = opts.get_double("alpha_obs", 0.5, 0.0, 1.0);
  s.final_criterion = opts.get_choice("criterion", "maxq", {"maxq", "maxtries"}) == "maxq" ? planner::FinalCriterion::MaxQ
                                                                                         : planner::FinalCriterion::MaxTries;
  s.reuse_tree = opts.get_bool("reuse", reuse);
  s.backup = opts.get_choice("backup", leaf == LeafKind::Posterior ? "expected" : "sampled", {"sampled", "expected"}) == "sampled"
                 ? planner::Backup::Sampled
                 : planner::Backup::Expected;
  s.max_observation_nodes = static_cast<std::size_t>(opts.get_int("max_nodes", 200'000, 16, 100'000'000));
  s.max_time = opts.get_double("time", std::numeric_limits<double>::infinity(), 1e-6, std::numeric_limits<double>::infinity());
  o.leaf = parse_leaf_kind(opts.get_text("rollout", leaf == LeafKind::Posterior ? "posterior" : "best-arm"), opts.field("rollout"));
  s.estimate_at_depth_limit = opts.get_bool("depth_limit_value", o.leaf == LeafKind::Posterior);
  // The posterior leaf is the value of exploiting the posterior forever: a policy the agent can follow.
  s.leaf_is_lower_bound = o.leaf == LeafKind::Posterior && s.backup == planner::Backup::Expected;
  s.expand_all_observations = opts.get_bool("expand_all", s.backup == planner::Backup::Expected);
  o.planning_discount = opts.get_double("gamma", -1.0, -1.0, 1.0);
  o.exact_rewards = opts.get_bool("exact_rewards", o.leaf == LeafKind::Posterior);
  return o;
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
      {"myopic", "one-step value of information on the exact belief (after Barnett et al.)", "", false},
      {"ats", "the paper's ATS: POMCPOW on the HUB-POMDP, one action per teacher (specific selection)", kAtsHelp, false},
      {"ats-general", "ATS with general selection: one query action, the teacher drawn at random", kAtsHelp, false},
      {"ats-posterior",
       "ATS that values information correctly: leaves are worth exploiting their exact posterior for the rest of "
       "the episode",
       std::string(kAtsHelp) + "; defaults here: rollout=posterior, c=5, queries=500, reuse=1, backup=expected, expand_all=1, exact_rewards=1",
       false},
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
  } else if (spec_.name == "myopic") {
    build_ = [](const PolicyContext& ctx) { return std::make_unique<MyopicPolicy>(ctx); };
  } else if (spec_.name == "ats" || spec_.name == "ats-general" || spec_.name == "ats-posterior") {
    const bool posterior = spec_.name == "ats-posterior";
    const AtsOptions o = posterior ? ats_options(opts, LeafKind::Posterior, kPosteriorUcb, kPosteriorQueries, true)
                                   : ats_options(opts, LeafKind::BestArm, 1.0, 1000, false);
    selection_ = spec_.name == "ats-general" ? Selection::General : Selection::Specific;
    build_ = [o](const PolicyContext& ctx) {
      AtsOptions with_clock = o;
      with_clock.search.clock = ctx.clock;
      if (std::isfinite(o.search.max_time) && !ctx.clock)
        throw ScenarioError("policy ats.time", "a time budget needs a clock, which this front end does not provide");
      return std::make_unique<AtsPolicy>(ctx, with_clock);
    };
  } else {
    std::string names;
    for (const auto& p : list_policies()) names += (names.empty() ? "" : ", ") + p.name;
    throw ScenarioError("policy", "unknown policy \"" + spec_.name + "\" (known: " + names + ")");
  }
  opts.finish();
}

std::unique_ptr<Policy> PolicyFactory::make(const PolicyContext& ctx) const { return build_(ctx); }

}  // namespace hublab
