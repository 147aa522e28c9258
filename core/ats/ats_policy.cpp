#include "ats/ats_policy.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "scenario/scenario_error.h"

namespace hublab {
namespace {

planner::PomcpowOptions seeded(planner::PomcpowOptions o, std::uint64_t seed) {
  o.seed = seed;
  return o;
}



}  // namespace

AtsPolicy::AtsPolicy(const PolicyContext& ctx, AtsOptions options)
    : model_(ctx.model), options_(std::move(options)),
      planning_(ctx.model, options_.planning_discount < 0 ? ctx.model.discount() : options_.planning_discount),
      posteriors_(needs_posteriors(options_.leaf) || options_.exact_rewards ? std::make_unique<HistoryPosteriors>(ctx.model, options_.posterior_budget_bytes, options_.query_summaries)
                                                                             : nullptr),
      estimator_(planning_, posteriors_.get(), options_.leaf),
      search_(options_.expected_backup ? make_search<planner::ExpectedBackup>(planning_, seeded(options_.search, ctx.seed))
                                       : make_search<planner::SampledBackup>(planning_, seeded(options_.search, ctx.seed))),
      repeated_(options_.repeats >= 2 ? std::make_unique<RepeatedQueries>(ctx.model) : nullptr), steps_(ctx.steps) {
  estimator_.set_exact_rewards(options_.exact_rewards);
  // The filter's own stream, so that the planner's draws do not depend on it.
  if (options_.filter_particles > 0) filter_ = std::make_unique<ParticleBelief>(ctx.model, options_.filter_particles, derive_seed(ctx.seed, {0xf1173e5ULL}));
}

int AtsPolicy::act(const ProductBelief& belief) {
  if (!filter_) planning_.set_root_belief(belief);  // root particles from the exact belief (the filter has its own)
  estimator_.begin_search(belief, search_->planning_depth(), steps_ - step_);
  last_action_ = search_->plan(AtsRoots{planning_, filter_.get()}, estimator_);
  estimator_.end_search();
  last_search_ = search_->summary();
  took_plan_ = false;
  if (options_.repeats >= 2) {
    const double gamma = options_.planning_discount < 0 ? model_.discount() : options_.planning_discount;
    last_plan_ = options_.repeat_stopping ? repeated_->best_stopping_plan(belief, steps_ - step_, gamma, options_.repeats, {options_.repeat_pulls, options_.repeat_cross_checks})
                                          : repeated_->best_plan(belief, steps_ - step_, gamma, options_.repeats);
    double best_q = -std::numeric_limits<double>::infinity();
    for (const auto& r : last_search_.root) best_q = std::max(best_q, r.q);
    if (last_plan_.action >= 0 && last_plan_.value > best_q) {
      last_action_ = last_plan_.action;
      took_plan_ = true;
    }
  }
  return last_action_;
}

void AtsPolicy::observe(int action, const Observation& obs) {
  ++step_;
  if (filter_) filter_->update(action, obs);
  search_->advance(action, planning_.encode(obs));
}

PolicyInsight AtsPolicy::inspect() const {
  PolicyInsight in;
  in.kind = "planner";
  if (last_action_ < 0) {
    in.summary = "plans each step with POMCPOW from the exact belief";
    return in;
  }
  for (const auto& r : last_search_.root) in.actions.push_back({r.action, r.q, r.visits});
  in.best_path = last_search_.best_path;
  in.tree_queries = last_search_.queries;
  in.observation_nodes = last_search_.observation_nodes;
  in.action_nodes = last_search_.action_nodes;
  const bool pulls = last_plan_.action >= 0 && model_.is_arm(last_plan_.action);
  const std::string verb = pulls                      ? "pulling"
                           : last_plan_.partner >= 0 ? "asking it or " + model_.action_name(last_plan_.partner)
                                                     : "asking";
  const std::string plan = last_plan_.stopping ? verb + " until stopping pays (at most " +
                                                     std::to_string(last_plan_.repeats) + " times)"
                                               : std::to_string(last_plan_.repeats) + " repeated questions";
  if (took_plan_)
    in.summary = "chose " + model_.action_name(last_action_) + ", the first of " + plan + " then exploiting, worth " +
                 std::to_string(last_plan_.value) + ": more than any root action's Q after " + std::to_string(last_search_.queries) +
                 " simulations";
  else
    in.summary = "chose " + model_.action_name(last_action_) + " after " + std::to_string(last_search_.queries) + " simulations (" +
                 (options_.search.final_criterion == planner::FinalCriterion::MaxQ ? "highest Q" : "most visits") + ")";
  if (!took_plan_ && last_plan_.action >= 0)
    in.summary += "; the best repeated plan (" + model_.action_name(last_plan_.action) + ", " + plan + ") was worth " + std::to_string(last_plan_.value);
  if (filter_)
    in.summary += "; root particles from a " + std::to_string(filter_->size()) + "-particle filter holding " +
                  std::to_string(filter_->distinct_states()) + " distinct states";
  return in;
}

namespace {

// ats-posterior's defaults, chosen on the paper's instance (20 tasks x 10 runs,
// docs/REPRODUCTION.md): its values are on the scale of the whole remaining
// episode, so the exploration constant is larger than the paper's c = 1; with
// expected backups half the queries and tree reuse lose nothing measurable.
struct FamilyDefaults {
  LeafKind leaf;
  double ucb_c;
  int queries;
  bool reuse;
};
constexpr FamilyDefaults kPaperDefaults{LeafKind::BestArm, 1.0, 1000, false};
constexpr FamilyDefaults kPosteriorDefaults{LeafKind::Posterior, 5.0, 500, true};

// The options shared by the ATS family. Every getter runs whatever the
// others say, so that the registry can list them all.
AtsOptions ats_options(PolicyOptions& opts, const FamilyDefaults& d) {
  AtsOptions o;
  auto& s = o.search;
  const bool posterior_default = d.leaf == LeafKind::Posterior;
  s.tree_queries = opts.get_int("queries", d.queries, 1, 100'000'000, "tree queries (simulations) per step");
  s.max_depth = opts.get_int("depth", 4, 1, 100'000, "maximum depth of the search tree");
  s.ucb_c = opts.get_double("c", d.ucb_c, 0.0, 1e12, "UCB exploration constant (on raw values)");
  s.k_action = opts.get_double("k_action", 10.0, 0.0, 1e12, "action progressive widening: k");
  s.alpha_action = opts.get_double("alpha_action", 0.5, 0.0, 1.0, "action progressive widening: alpha");
  s.k_observation = opts.get_double("k_obs", 10.0, 0.0, 1e12, "observation progressive widening: k");
  s.alpha_observation = opts.get_double("alpha_obs", 0.5, 0.0, 1.0, "observation progressive widening: alpha");
  s.final_criterion = opts.get_choice("criterion", "maxq", {"maxq", "maxtries"}, "the action taken: highest Q or most visits") == "maxq"
                          ? planner::FinalCriterion::MaxQ
                          : planner::FinalCriterion::MaxTries;
  s.reuse_tree = opts.get_bool("reuse", d.reuse, "keep the subtree of what happened for the next step");
  o.expected_backup = opts.get_choice("backup", posterior_default ? "expected" : "sampled", {"sampled", "expected"},
                                      "sampled: running means; expected: children weighted by exact observation probabilities") == "expected";
  s.max_observation_nodes = static_cast<std::size_t>(
      opts.get_int("max_nodes", 200'000, 16, 100'000'000, "memory budget: most observation nodes in the tree"));
  s.max_time = opts.get_double("time", std::numeric_limits<double>::infinity(), 1e-6, std::numeric_limits<double>::infinity(),
                               "seconds per step (needs the native clock; not reproducible)");
  o.leaf = parse_leaf_kind(
      opts.get_choice("rollout", posterior_default ? "posterior" : "best-arm",
                      {"best-arm", "best-arm-particle", "random-arm", "random-action", "posterior"},
                      "leaf value: best-arm under the leaf's exact posterior (the paper's text), best-arm-particle (the original "
                      "code's clairvoyant reading), random-arm, random-action, or posterior (exploit the posterior for the rest of "
                      "the episode)"),
      opts.field("rollout"));
  s.estimate_at_depth_limit = opts.get_bool("depth_limit_value", o.leaf == LeafKind::Posterior, "value nodes at the depth limit");
  // The posterior leaf is the value of exploiting the posterior forever: a policy the agent can follow.
  s.leaf_is_lower_bound = o.leaf == LeafKind::Posterior && o.expected_backup;
  s.expand_all_observations = opts.get_bool("expand_all", o.expected_backup,
                                            "create every observation child at once (needs backup=expected)");
  o.planning_discount = opts.get_double("gamma", -1.0, -1.0, 1.0, "discount inside the tree; -1: the scenario's (1: the paper's \"finite\" ATS)");
  o.exact_rewards = opts.get_bool("exact_rewards", o.leaf == LeafKind::Posterior, "tree rewards from each node's exact posterior");
  const bool particles = opts.get_choice("belief", "exact", {"exact", "particles"},
                                         "root particles from the exact belief, or from the original code's bootstrap particle filter") == "particles";
  const int filter_size = opts.get_int("particles", 10'000, 1, 10'000'000, "belief=particles: the filter's size (the original's: 10,000)");
  o.filter_particles = particles ? filter_size : 0;
  o.repeats = opts.get_int("repeats", 0, 0, 1024,
                           "after each search, also value asking one question 2, 4, ... up to this many times then exploiting, and take "
                           "its first question when worth more (0: off; docs/ATS.md)");
  o.repeat_stopping = opts.get_bool("stopping", false,
                                    "repeats: ask one question until stopping is worth more (optimal stopping on its answers, at most "
                                    "repeats of them) instead of a fixed 2, 4, ... times");
  o.repeat_pulls = opts.get_bool("pulls", false,
                                 "stopping: also value pulling one arm until stopping is worth more (at most repeats pulls), and "
                                 "take its first pull when worth more");
  o.posterior_budget_bytes = 1024.0 * 1024.0 * opts.get_double("posterior_mb", o.posterior_budget_bytes / (1024.0 * 1024.0), 0.0, 1e7,
                                                               "memory budget: MiB of the tree's stored exact posteriors (past it they "
                                                               "are computed again when needed: the same results, slower)");
  const std::string summaries = opts.get_choice("summaries", "auto", {"auto", "off", "on"},
                                                "query outcomes' posteriors from marginals of the parent's weights: auto where that "
                                                "pays (large grids), off the direct pass over every hypothesis, on wherever the grid "
                                                "allows; equal up to rounding");
  o.query_summaries = summaries == "auto" ? QuerySummaries::Auto : summaries == "off" ? QuerySummaries::Never : QuerySummaries::Always;
  o.repeat_cross_checks = opts.get_bool("cross", false,
                                        "stopping: also value asking the best plan's question of a second teacher in turn (optimal "
                                        "stopping on both teachers' answers), and take its first question when worth more");
  if (o.repeat_cross_checks && !o.repeat_stopping) throw ScenarioError(opts.field("cross"), "needs stopping=1: cross-checks compete as stopping plans");
  if (o.repeat_pulls && !o.repeat_stopping) throw ScenarioError(opts.field("pulls"), "needs stopping=1: pulls compete as stopping plans");
  if (o.repeat_stopping && o.repeats < 2) throw ScenarioError(opts.field("stopping"), "needs repeats >= 2: the most answers a stopping plan may ask");
  if (o.repeats >= 2 && !(o.leaf == LeafKind::Posterior && o.expected_backup))
    throw ScenarioError(opts.field("repeats"), "needs rollout=posterior and backup=expected: the values compared must both be of the whole remaining episode");
  return o;
}

// The most memory an AtsPolicy with options `o` takes over `steps` steps:
// the tree at its largest (planner::tree_size_bound), its particle pool, and
// one exact posterior per observation node when the leaves or rewards use them.
// `summary_bytes`: what its HistoryPosteriors spends on summaries of query outcomes.
double ats_memory_bytes(const AtsOptions& o, const GridCounts& g, double summary_bytes, double discount, Selection selection, bool chooses_pairs,
                        int steps) {
  const double gamma = o.planning_discount < 0 ? discount : o.planning_discount;
  const double pairs_per_query = chooses_pairs ? g.pairs : 1.0;  // HubModel's actions: a group of queries per teacher (or one), a query per pair
  const int actions = static_cast<int>(g.arms + (selection == Selection::Specific ? g.teachers : 1.0) * pairs_per_query);
  // Expanding a pull creates one node per item; a query one per (pair, label) (one pair when the agent chose it),
  // and per teacher under general selection.
  const double query_outcomes = query_action_outcomes(g, selection == Selection::General, chooses_pairs);
  const planner::TreeSize t = planner::tree_size_bound(o.search, gamma, static_cast<int>(std::min(g.items, query_outcomes)),
                                                       static_cast<int>(std::min(std::max(g.items, query_outcomes), 1e9)), steps);
  const double tree = o.expected_backup ? search_bytes<planner::ExpectedBackup>(t, actions, o.search.reuse_tree)
                                       : search_bytes<planner::SampledBackup>(t, actions, o.search.reuse_tree);
  double bytes = tree + HubPlanningModel::memory_bytes(g, t.particles / std::max(1, planner::planning_depth(o.search, gamma)));
  if (needs_posteriors(o.leaf) || o.exact_rewards)  // the posteriors (the tree counts each node's handle and probability)
    bytes += HistoryPosteriors::memory_bytes(g, t.observation_nodes, std::min(t.observation_nodes, t.action_nodes), o.posterior_budget_bytes,
                                             planner::planning_depth(o.search, gamma)) + summary_bytes + 16.0 * steps;
  // The filter: each particle's state and state id twice (resampling), its likelihood, and the guided
  // table's running sum and guide; one likelihood per utility hypothesis or distribution.
  if (o.filter_particles > 0) bytes += o.filter_particles * (2.0 * 4.0 * (2.0 + g.arms) + 8.0 + 12.0) + 8.0 * std::max(g.utility_vectors, g.distributions);
  if (o.repeats >= 2) bytes += RepeatedQueries::memory_bytes(g, o.repeats) + (o.repeat_stopping ? RepeatedQueries::kStoppingMemoBytes : 0.0);
  return bytes;
}

// One step of an AtsPolicy with options `o` (policy/step_work.h): its
// simulations, and the exact posteriors of the nodes they create when the
// leaves or rewards use them. Per simulation, posteriors aside (hublab_bench
// BM_Scale* on the smallest grid): 0.25 us with sampled backups, 0.4 us with
// expected ones (every child's probability and leaf value).
StepWork ats_step_work(const AtsOptions& o, const GridCounts& g, const AnswerWork& answers, Selection selection, bool chooses_pairs) {
  const double per_simulation = o.expected_backup ? 0.4e-6 : 0.25e-6;
  StepWork w = tree_search_work(g, answers, o.search.tree_queries, selection == Selection::General, chooses_pairs, o.search.expand_all_observations,
                                per_simulation, static_cast<double>(o.search.max_observation_nodes));
  if (!needs_posteriors(o.leaf) && !o.exact_rewards) {  // rollouts on particles instead
    const StepWork belief = belief_update_work(g);
    w.posterior_visits = belief.posterior_visits;
    w.posteriors = belief.posteriors;
    w.summary_visits = 0.0;
  }
  if (std::isfinite(o.search.max_time)) w.budget_seconds = o.search.max_time;
  if (o.filter_particles > 0) w.unmodelled = "belief=particles";
  if (o.repeats >= 2) w.unmodelled = "repeats";
  return w;
}

PolicyEntry ats_entry(const char* name, const char* summary, const FamilyDefaults& defaults, Selection selection) {
  return {name, summary, [defaults, selection](PolicyOptions& opts, const Scenario& sc) {
            const AtsOptions o = ats_options(opts, defaults);
            const std::string time_field = opts.field("time");
            PolicyRecipe r{[o, time_field](const PolicyContext& ctx) {
                             AtsOptions with_clock = o;
                             with_clock.search.clock = ctx.clock;
                             if (std::isfinite(o.search.max_time) && !ctx.clock)
                               throw ScenarioError(time_field, "a time budget needs a clock, which this front end does not provide");
                             return std::make_unique<AtsPolicy>(ctx, with_clock);
                           },
                           selection, false};
            const bool pairs = sc.query_choice == QueryChoice::Agent;
            const GridCounts g = grid_counts(sc);
            const double outcomes = query_action_outcomes(g, selection == Selection::General, pairs);
            r.memory_bytes = [o, g, summaries = query_summary_bytes(sc, outcomes, o.query_summaries), discount = sc.discount, selection,
                              pairs](int steps) { return ats_memory_bytes(o, g, summaries, discount, selection, pairs, steps); };
            const AnswerWork answers = answer_work(sc, outcomes, o.query_summaries);
            r.step_work = [o, g, answers, selection, pairs] {
              return ats_step_work(o, g, answers, selection, pairs);
            };
            return r;
          }};
}

}  // namespace

PolicyEntry ats_policy_entry() {
  return ats_entry("ats", "the paper's ATS: POMCPOW on the HUB-POMDP, one action per teacher (specific selection)", kPaperDefaults,
                   Selection::Specific);
}

PolicyEntry ats_general_policy_entry() {
  return ats_entry("ats-general", "ATS with general selection: one query action, the teacher drawn at random", kPaperDefaults,
                   Selection::General);
}

PolicyEntry ats_posterior_policy_entry() {
  return ats_entry("ats-posterior",
                   "ATS that values information correctly: leaves are worth exploiting their exact posterior for the rest of "
                   "the episode",
                   kPosteriorDefaults, Selection::Specific);
}

}  // namespace hublab
