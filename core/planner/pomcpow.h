// POMCPOW: partially observable Monte Carlo planning with observation widening.
//
// The algorithm (Sunberg and Kochenderfer, "Online algorithms for POMDPs with
// continuous state, action, and observation spaces", ICAPS 2018; the reference
// implementation is POMCPOW.jl, whose option names and defaults we keep). Each
// of `tree_queries` simulations draws a state s from the root belief and calls
// simulate(root, s, depth):
//
//   simulate(h, s, d):
//     if d = 0 or s is terminal: return 0
//     a  <- ACTION PROG WIDEN(h), then argmax over tried a of
//             Q(ha) + c sqrt(log N(h) / N(ha))          (untried: +infinity)
//     s', o, r <- G(s, a)                                  (the generative model)
//     if |C(ha)| <= k_o N(ha)^alpha_o:                     (observation widening)
//       M(hao) += 1, creating node hao if o is new (or any o, without check_repeat_obs)
//     else:
//       o <- a child of ha drawn with probability M(hao) / sum M
//     B(hao) += s' with weight Z(o | s, a, s')             (a weighted particle belief)
//     if hao was just created:
//       total <- r + gamma * ESTIMATE(s', hao, d - 1)      (leaf: rollout or value)
//     else:
//       s', r <- a particle of B(hao) drawn by weight
//       total <- r + gamma * simulate(hao, s', d - 1)
//     (at d = 0 simulate returns 0, or with estimate_at_depth_limit ESTIMATE(s, h, 0))
//     N(h) += 1, N(ha) += 1, Q(ha) += (total - Q(ha)) / N(ha)
//     return total
//
// The action taken is the root child of maximum Q (or, with MaxTries, of most
// visits). The depth is at most max_depth and, when gamma < 1, at most
// ceil(log(eps) / log(gamma)).
//
// The tree lives in flat vectors indexed by node id; observation nodes keep
// their particles in a per-search arena (planner/weighted_particles.h) whose
// memory is reused between searches, so steady-state planning allocates
// nothing. One seeded random stream per planner; the model and the estimator
// draw from it.
//
// The model concept (GenerativePomdp) is all POMCPOW needs: a number of
// actions, a discount, a terminal test, a generative step and observation
// weights. Any POMDP fits: planner/tiger_pomdp.h holds a second, non-HUB one.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include "planner/pomcpow_options.h"
#include "planner/search_arena.h"
#include "planner/weighted_particles.h"
#include "random/cumulative_draw.h"
#include "random/rng.h"

namespace hublab::planner {

template <class State, class Observation>
struct Transition {
  State next;
  Observation observation;
  double reward = 0.0;
};

// What POMCPOW needs of a model M, all of it (planner/tiger_pomdp.h and
// examples/tiger hold complete models):
//   types     M::State: copyable (particles are copies);
//             M::Observation: default-constructible (the root's label),
//             copyable, and comparable with == (check_repeat_obs merges equal
//             observations, and tree reuse finds the one received);
//   members   int num_actions() const: actions are 0..num_actions()-1;
//             double discount() const: gamma in (0, 1];
//             bool is_terminal(const State&) const;
//             Transition<State, Observation> generate(const State&, int a, Rng&) const:
//               one step s -> (s', o, r), drawing only from the Rng given;
//             double observation_weight(const State& s, int a, const State& s', const Observation& o) const:
//               Z(o | s, a, s'), up to a factor that may depend on (a, o) but not on the states.
// Pomcpow<M> checks each with a static_assert that names what is missing.
template <class M>
concept PomdpTypes = requires {
  typename M::State;
  typename M::Observation;
} && std::copyable<typename M::State> && std::copyable<typename M::Observation> &&
                     std::default_initializable<typename M::Observation> && std::equality_comparable<typename M::Observation>;

template <class M>
concept GenerativePomdp = PomdpTypes<M> && requires(const M& m, const typename M::State& s, int a, Rng& rng,
                                                    const typename M::Observation& o) {
  { m.num_actions() } -> std::convertible_to<int>;
  { m.discount() } -> std::convertible_to<double>;
  { m.is_terminal(s) } -> std::convertible_to<bool>;
  { m.generate(s, a, rng) } -> std::same_as<Transition<typename M::State, typename M::Observation>>;
  { m.observation_weight(s, a, s, o) } -> std::convertible_to<double>;
};

// The static_asserts: one message per requirement, in the order a model is written.
template <class M>
constexpr bool check_generative_pomdp() {
  static_assert(requires { typename M::State; }, "POMCPOW model: needs a type M::State");
  static_assert(requires { typename M::Observation; }, "POMCPOW model: needs a type M::Observation");
  if constexpr (requires {
                  typename M::State;
                  typename M::Observation;
                }) {
    using S = typename M::State;
    using O = typename M::Observation;
    static_assert(std::copyable<S>, "POMCPOW model: M::State must be copyable (particles are copies)");
    static_assert(std::default_initializable<O>, "POMCPOW model: M::Observation needs a default constructor (the root's label)");
    static_assert(std::copyable<O>, "POMCPOW model: M::Observation must be copyable");
    static_assert(std::equality_comparable<O>, "POMCPOW model: M::Observation needs operator== (equal observations share a node)");
    static_assert(requires(const M& m) { { m.num_actions() } -> std::convertible_to<int>; },
                  "POMCPOW model: needs int num_actions() const");
    static_assert(requires(const M& m) { { m.discount() } -> std::convertible_to<double>; },
                  "POMCPOW model: needs double discount() const");
    static_assert(requires(const M& m, const S& s) { { m.is_terminal(s) } -> std::convertible_to<bool>; },
                  "POMCPOW model: needs bool is_terminal(const State&) const");
    static_assert(requires(const M& m, const S& s, int a, Rng& rng) { { m.generate(s, a, rng) } -> std::same_as<Transition<S, O>>; },
                  "POMCPOW model: needs Transition<State, Observation> generate(const State&, int, Rng&) const");
    static_assert(requires(const M& m, const S& s, int a, const O& o) { { m.observation_weight(s, a, s, o) } -> std::convertible_to<double>; },
                  "POMCPOW model: needs double observation_weight(const State&, int, const State&, const Observation&) const");
  }
  return true;
}

// Where a leaf estimate is asked for: the new observation node `node`, reached
// from observation node `parent` by `action` and `observation`, with
// `depth_left` steps of the planning horizon left below it. With
// estimate_at_depth_limit, an existing node reached with no depth left is
// also valued: then parent = action = -1 and depth_left = 0.
template <class Observation>
struct Leaf {
  int node = 0;
  int parent = 0;
  int action = 0;
  const Observation* observation = nullptr;
  int depth_left = 0;
};

// Values new leaves: a rollout policy, a value function, or anything else.
// The node ids let an estimator keep data per node (they restart at clear()).
template <class State, class Observation>
class LeafEstimator {
 public:
  virtual ~LeafEstimator() = default;
  virtual double estimate(const State& s, const Leaf<Observation>& leaf, Rng& rng) = 0;
  // The tree was emptied; node ids will be reused.
  virtual void clear() {}
  // An estimator that knows the exact expected reward of an action at a node
  // (for example from the node's exact posterior) may return it here; the
  // tree then uses it instead of the sampled reward (a Rao-Blackwellisation:
  // same expectation, less variance). The default keeps sampled rewards.
  virtual bool has_node_rewards() const { return false; }
  virtual double node_reward(int /*node*/, int /*action*/) { return 0.0; }
  // For Backup::Expected: P(o | h, a) of the observation that created `node`,
  // valid once estimate() has been called for it.
  virtual bool has_observation_probabilities() const { return false; }
  virtual double observation_probability(int /*node*/) { return 1.0; }
  // For expand_all_observations: every observation `action` can produce at `node`.
  virtual bool enumerates_observations() const { return false; }
  virtual void observations(int /*node*/, int /*action*/, std::vector<Observation>& /*out*/) {}
  // Tree reuse kept only the subtree of the step taken and renumbered it:
  // node `old` is now `new_id[old]` (-1: dropped), in the same order, the new
  // root is node 0. Per-node data must move with it.
  virtual void compact(const std::vector<int>& /*new_id*/) {}
};

// What the web page and the tests can see of a search.
struct RootActionStats {
  int action = 0;
  int visits = 0;
  double q = 0.0;
};
struct TreeSummary {
  int queries = 0;                      // simulations run in the last search
  std::vector<RootActionStats> root;    // every tried root action
  std::vector<int> best_path;           // actions along the most visited path
  std::size_t observation_nodes = 0;
  std::size_t action_nodes = 0;
};

// The depth simulations start with: max_depth, limited by eps when gamma < 1.
inline int planning_depth(const PomcpowOptions& o, double gamma) {
  int d = o.max_depth;
  if (gamma < 1.0) d = static_cast<int>(std::min<double>(d, std::ceil(std::log(o.eps) / std::log(gamma))));
  return d;
}

// How large a tree can get, for sizing memory before a run (Pomcpow::memory_bytes).
struct TreeSize {
  double observation_nodes = 0.0;
  double action_nodes = 0.0;
  double particles = 0.0;  // states kept in the nodes' particle beliefs
};

// The largest tree over an episode of `plans` searches, where expanding an
// action creates between `fewest_outcomes` and `most_outcomes` observation
// nodes with expand_all_observations (the fewest and most observations an
// action has), one otherwise. Each query adds at most one expansion and one
// particle per level; every action node is expanded by the query that adds
// it, so action nodes are at most observation nodes / fewest outcomes. The
// budget caps nodes at max_observation_nodes plus the last query's expansion.
// With reuse_tree the tree is the subtree kept from the last step plus one
// search's growth, and a search starts below half the budget (or from a
// cleared tree); the kept subtree is a fraction of the last tree, but one that
// may approach all of it (a model with few likely observations keeps most of
// its tree step after step), so the bound is the budget's. Particles live as
// long as their nodes: with reuse, until the budget clears the tree, at one
// new node per query (POMCPOW's queries end by creating a node unless they
// reach the depth limit).
inline TreeSize tree_size_bound(const PomcpowOptions& o, double gamma, int fewest_outcomes, int most_outcomes, int plans) {
  const bool all = o.expand_all_observations;
  const double q = o.tree_queries, c = all ? most_outcomes : 1, budget = static_cast<double>(o.max_observation_nodes);
  const double depth = std::min<double>(planning_depth(o, gamma), 1e6);
  double nodes = std::min(budget + c, 1.0 + q * c);
  if (o.reuse_tree) nodes = std::min({budget + c, budget / 2.0 + q * c, 1.0 + plans * q * c});
  const double alive = o.reuse_tree ? std::min<double>(plans, std::ceil(budget / 2.0 / std::max(q, 1.0)) + 1.0) : 1.0;
  TreeSize t;
  t.observation_nodes = nodes;
  t.action_nodes = nodes / (all ? std::max(fewest_outcomes, 1) : 1) + 1.0;
  t.particles = alive * q * depth;
  return t;
}

// sqrt(log n) and 1 / sqrt(n) for the small counts that dominate UCB, computed
// once per program (the same bits as computing them each time).
struct UcbTables {
  static constexpr int kSize = 4096;
  std::array<double, kSize> sqrt_log{};  // 0 for n <= 1
  std::array<double, kSize> inverse_sqrt{};
  UcbTables() {
    for (int n = 2; n < kSize; ++n) sqrt_log[static_cast<std::size_t>(n)] = std::sqrt(std::log(static_cast<double>(n)));
    for (int n = 1; n < kSize; ++n) inverse_sqrt[static_cast<std::size_t>(n)] = 1.0 / std::sqrt(static_cast<double>(n));
  }
};
inline const UcbTables& ucb_tables() {
  static const UcbTables tables;
  return tables;
}

template <class Model>
class Pomcpow {
  static_assert(check_generative_pomdp<Model>());

 public:
  using State = typename Model::State;
  using Observation = typename Model::Observation;
  using Estimator = LeafEstimator<State, Observation>;

  // Keeps a reference to `model`, which must outlive the planner.
  Pomcpow(const Model& model, PomcpowOptions options) : model_(model), opt_(std::move(options)), rng_(opt_.seed) {
    if (opt_.tree_queries < 0) throw std::invalid_argument("pomcpow: tree_queries must be >= 0");
    if (opt_.clock_check_interval < 1) throw std::invalid_argument("pomcpow: clock_check_interval must be >= 1");
    if (std::isfinite(opt_.max_time) && !opt_.clock) throw std::invalid_argument("pomcpow: max_time needs a clock");
    clear();
  }

  // The particles' states are destroyed before their arenas.
  ~Pomcpow() {
    for (auto& b : beliefs_) b.destroy();
  }
  Pomcpow(Pomcpow&&) = default;  // the moved-from planner keeps no particles

  // Searches from the root belief, drawn from by `sample_root(rng)`, and
  // returns the action to take.
  template <class RootSampler>
  int plan(RootSampler&& sample_root, Estimator& estimator) {
    estimator_ = &estimator;
    has_node_rewards_ = estimator.has_node_rewards();
    if (opt_.backup == Backup::Expected && !estimator.has_observation_probabilities())
      throw std::invalid_argument("pomcpow: Backup::Expected needs observation probabilities from the estimator");
    if (opt_.expand_all_observations && (opt_.backup != Backup::Expected || !estimator.enumerates_observations()))
      throw std::invalid_argument("pomcpow: expand_all_observations needs Backup::Expected and an enumerating estimator");
    if (needs_reset_ || !opt_.reuse_tree || created_nodes() >= opt_.max_observation_nodes / 2) {
      clear();
      estimator.clear();
      needs_reset_ = false;
    }
    const double start = std::isfinite(opt_.max_time) ? opt_.clock() : 0.0;
    const int depth = planning_depth();
    queries_ = 0;
    try {
      if (opt_.backup == Backup::Expected && obs_[static_cast<std::size_t>(root_)].total_n == 0) {
        // The root's own leaf value stands in for observations not generated yet.
        const Leaf<Observation> leaf{root_, -1, -1, &obs_[static_cast<std::size_t>(root_)].label, depth};
        NodeValue& r = values_[static_cast<std::size_t>(root_)];
        r.leaf_value = r.value = estimator.estimate(sample_root(rng_), leaf, rng_);
      }
      for (int i = 0; i < opt_.tree_queries; ++i) {
        if (created_nodes() >= opt_.max_observation_nodes) break;  // the memory budget
        if (std::isfinite(opt_.max_time) && i % opt_.clock_check_interval == 0 && i > 0 &&
            opt_.clock() - start >= opt_.max_time)
          break;
        const State s = sample_root(rng_);
        if (model_.is_terminal(s)) continue;
        simulate(root_, s, depth);
        ++queries_;
      }
    } catch (...) {
      if (opt_.default_action < 0) throw;
      return opt_.default_action;
    }
    const int best = best_root_child();
    if (best < 0) {
      if (opt_.default_action < 0) throw std::runtime_error("pomcpow: search ran no query");
      return opt_.default_action;
    }
    return act_[static_cast<std::size_t>(best)].action;
  }

  // With reuse_tree: the subtree below (action, observation) becomes the
  // tree, renumbered from 0 in creation order (the rest is unreachable and
  // dropped, so memory follows what the tree uses), or the tree is cleared if
  // that branch was never built. The budget still counts every node created
  // since the last clear, as if none were dropped: searches are the same.
  void advance(int action, const Observation& observation) {
    if (!opt_.reuse_tree) return;
    const int ha = find_action(root_, action);
    const int hao = ha < 0 ? -1 : find_child(ha, observation);
    if (hao < 0) {
      needs_reset_ = true;  // the next plan() starts afresh
      return;
    }
    keep_subtree(hao);
  }

  TreeSummary summary() const {
    TreeSummary t;
    t.queries = queries_;
    t.observation_nodes = obs_.size();
    for (const ObsNode& node : obs_) t.action_nodes += static_cast<std::size_t>(node.n_tried);
    const ObsNode& r = obs_[static_cast<std::size_t>(root_)];
    for (int i = 0; i < r.n_tried; ++i) {
      const ActNode& a = act_[static_cast<std::size_t>(r.act_begin + i)];
      t.root.push_back({a.action, a.n, a.v});
    }
    for (int h = root_; h >= 0;) {  // follow the most visited action, then observation
      int best = -1;
      const ObsNode& node = obs_[static_cast<std::size_t>(h)];
      for (int i = 0; i < node.n_tried; ++i) {
        const int ha = node.act_begin + i;
        if (best < 0 || act_[static_cast<std::size_t>(ha)].n > act_[static_cast<std::size_t>(best)].n) best = ha;
      }
      if (best < 0 || act_[static_cast<std::size_t>(best)].n == 0) break;
      t.best_path.push_back(act_[static_cast<std::size_t>(best)].action);
      int next = -1;
      for (int c = act_[static_cast<std::size_t>(best)].first_child; c >= 0; c = obs_[static_cast<std::size_t>(c)].next_sibling)
        if (next < 0 || obs_[static_cast<std::size_t>(c)].total_n > obs_[static_cast<std::size_t>(next)].total_n) next = c;
      h = next;
    }
    return t;
  }

  Rng& rng() { return rng_; }
  const PomcpowOptions& options() const { return opt_; }

 private:
  struct ObsNode {
    int total_n = 0;         // N(h)
    int count = 0;           // M(hao): times generated
    int next_sibling = -1;   // next child of the same action node
    int act_begin = -1;      // this node's block of num_actions() slots in act_, once it has an action
    int n_tried = 0;         // its action nodes: act_begin .. act_begin + n_tried - 1
    Observation label{};
  };
  // Backup::Expected only, kept apart so that sampled searches walk 24-byte
  // nodes (with an int observation): P(o | parent), the leaf value, and V(h).
  struct NodeValue {
    double probability = 1.0;
    double leaf_value = 0.0;
    double value = 0.0;
  };
  struct ActNode {  // doubles first: 32 bytes, two to a cache line
    double v = 0.0;            // Q(ha)
    double inverse_sqrt_n = std::numeric_limits<double>::infinity();  // 1 / sqrt(N(ha)), kept with N(ha): UCB's factor
    int n = 0;                 // N(ha)
    int action = 0;
    int first_child = -1;      // observation children, linked through next_sibling
    int n_generated = 0;       // |C(ha)| counted with repeats, as POMCPOW.jl's generated list
  };
  using NodeBelief = WeightedParticles<State>;  // the weighted particle belief of one observation node

 public:
  // The depth simulations start with: max_depth, limited by eps when gamma < 1.
  int planning_depth() const { return planner::planning_depth(opt_, model_.discount()); }

  // The bytes a tree of size `t` takes: the node vectors (the expected
  // backup's values and mean rewards counted whatever the backup; a block of num_actions
  // action nodes per expanded observation node) at the capacity
  // doubling gives them (the next power of two), and the particles (a state,
  // a reward and a weight each) in the arena: beliefs grown by doubling
  // leave up to as much again behind, and the arena's blocks double too;
  // with `reuse_tree` a second arena takes the kept particles at each step.
  static double memory_bytes(const TreeSize& t, int num_actions, bool reuse_tree) {
    const auto capacity = [](double n) { return std::exp2(std::ceil(std::log2(std::max(n, 1.0)))); };
    const double nodes = t.observation_nodes;
    const double blocks = std::min(nodes, t.action_nodes);  // a node's block comes with its first action node
    return capacity(nodes) * (sizeof(ObsNode) + sizeof(NodeValue) + sizeof(NodeBelief)) + capacity(blocks * num_actions) * (sizeof(ActNode) + sizeof(double)) +
           (reuse_tree ? 2.0 : 1.0) * (4.0 * t.particles * static_cast<double>(NodeBelief::bytes_per_particle) +
                                       static_cast<double>(SearchArena::kFirstBlock));
  }

 private:
  // Observation nodes created since the last clear, dropped ones included (the budget's count).
  std::size_t created_nodes() const { return obs_.size() + dropped_; }

  void clear() {
    obs_.clear();
    values_.clear();
    act_.clear();
    act_reward_mean_.clear();
    dropped_ = 0;
    // The particles of the last search are dead: the node slots start empty
    // and the arena is reused from its start.
    for (auto& b : beliefs_) b.destroy();
    arena_->reset();
    root_ = new_obs_node(Observation{});
  }

  int new_obs_node(const Observation& label) {
    const int id = static_cast<int>(obs_.size());
    ObsNode node;
    node.label = label;
    obs_.push_back(node);
    if (opt_.backup == Backup::Expected) values_.emplace_back();
    // Slots past the tree are empty: clear() and compact_particles() empty them.
    if (keep_particles_ && beliefs_.size() < obs_.size()) beliefs_.emplace_back();
    return id;
  }

  // Keeps the subtree below observation node `h` and renumbers it (advance()).
  void keep_subtree(int h) {
    std::vector<int>& new_obs = scratch_obs_ids_;
    new_obs.assign(obs_.size(), -1);
    std::vector<int>& stack = scratch_stack_;
    stack.assign(1, h);
    while (!stack.empty()) {  // mark what is reachable
      const int o = stack.back();
      stack.pop_back();
      new_obs[static_cast<std::size_t>(o)] = 0;
      const ObsNode& node = obs_[static_cast<std::size_t>(o)];
      for (int i = 0; i < node.n_tried; ++i)
        for (int c = act_[static_cast<std::size_t>(node.act_begin + i)].first_child; c >= 0; c = obs_[static_cast<std::size_t>(c)].next_sibling)
          stack.push_back(c);
    }
    // New ids in creation order: every kept node moves to a lower or equal id, so one forward pass moves them.
    int n_obs = 0;
    for (int& id : new_obs)
      if (id == 0) id = n_obs++;
    const auto remap = [](const std::vector<int>& ids, int id) { return id < 0 ? -1 : ids[static_cast<std::size_t>(id)]; };
    // Action blocks likewise, in their order in act_ (a node gets its block when first expanded).
    const auto actions = static_cast<std::size_t>(model_.num_actions());
    std::vector<int>& owner = scratch_act_ids_;  // the observation node of each block
    owner.assign(act_.size() / actions, -1);
    for (std::size_t o = 0; o < obs_.size(); ++o)
      if (obs_[o].act_begin >= 0) owner[static_cast<std::size_t>(obs_[o].act_begin) / actions] = static_cast<int>(o);
    std::size_t n_blocks = 0;
    for (std::size_t b = 0; b < owner.size(); ++b) {
      const int o = owner[b];
      if (o < 0 || new_obs[static_cast<std::size_t>(o)] < 0) continue;
      ObsNode& node = obs_[static_cast<std::size_t>(o)];
      const std::size_t to = n_blocks++ * actions;
      for (int i = 0; i < node.n_tried; ++i) {
        ActNode a = act_[b * actions + static_cast<std::size_t>(i)];
        a.first_child = remap(new_obs, a.first_child);
        act_[to + static_cast<std::size_t>(i)] = a;
        if (opt_.backup == Backup::Expected) act_reward_mean_[to + static_cast<std::size_t>(i)] = act_reward_mean_[b * actions + static_cast<std::size_t>(i)];
      }
      node.act_begin = static_cast<int>(to);
    }
    for (std::size_t o = 0; o < obs_.size(); ++o) {
      const int to = new_obs[o];
      if (to < 0) continue;
      const auto t = static_cast<std::size_t>(to);
      ObsNode node = obs_[o];
      node.next_sibling = remap(new_obs, node.next_sibling);
      obs_[t] = node;
      if (opt_.backup == Backup::Expected) values_[t] = values_[o];
    }
    if (keep_particles_) compact_particles(new_obs);
    dropped_ += obs_.size() - static_cast<std::size_t>(n_obs);
    obs_.resize(static_cast<std::size_t>(n_obs));
    if (opt_.backup == Backup::Expected) values_.resize(static_cast<std::size_t>(n_obs));
    act_.resize(n_blocks * actions);
    if (opt_.backup == Backup::Expected) act_reward_mean_.resize(act_.size());
    root_ = 0;
    if (estimator_) estimator_->compact(new_obs);
  }

  // Moves the kept nodes' particles (node o to slot new_obs[o]) into the
  // spare arena, which becomes the arena: the dropped nodes' particles would
  // otherwise stay in the arena until the tree is next cleared, and a reused
  // tree is cleared rarely. Kept nodes only move down, and each old node is
  // destroyed as it is read, so a slot is written after its old node is gone
  // and the slots past the kept ones end empty.
  void compact_particles(const std::vector<int>& new_obs) {
    spare_arena_->reset();
    for (std::size_t o = 0; o < new_obs.size(); ++o) {
      const NodeBelief moved = new_obs[o] < 0 ? NodeBelief{} : beliefs_[o].copy_into(*spare_arena_);
      beliefs_[o].destroy();
      if (new_obs[o] >= 0) beliefs_[static_cast<std::size_t>(new_obs[o])] = moved;
    }
    std::swap(arena_, spare_arena_);
  }

  int find_action(int h, int action) const {
    const ObsNode& node = obs_[static_cast<std::size_t>(h)];
    for (int i = 0; i < node.n_tried; ++i) {
      const int ha = node.act_begin + i;
      if (act_[static_cast<std::size_t>(ha)].action == action) return ha;
    }
    return -1;
  }

  int find_child(int ha, const Observation& o) const {
    for (int c = act_[static_cast<std::size_t>(ha)].first_child; c >= 0; c = obs_[static_cast<std::size_t>(c)].next_sibling)
      if (obs_[static_cast<std::size_t>(c)].label == o) return c;
    return -1;
  }

  void add_action(int h, int action) {
    if (obs_[static_cast<std::size_t>(h)].n_tried >= model_.num_actions()) return;  // only repeats can be left
    if (opt_.check_repeat_act && find_action(h, action) >= 0) return;
    append_action(h, action);
  }
  void append_action(int h, int action) {
    ObsNode& node = obs_[static_cast<std::size_t>(h)];
    if (node.act_begin < 0) {  // the node's first action: its block, contiguous so that UCB walks adjacent nodes
      node.act_begin = static_cast<int>(act_.size());
      act_.resize(act_.size() + static_cast<std::size_t>(model_.num_actions()));
      if (opt_.backup == Backup::Expected) act_reward_mean_.resize(act_.size());
    }
    ActNode& a = act_[static_cast<std::size_t>(node.act_begin + node.n_tried)];
    a = ActNode{};
    a.action = action;
    set_visits(a, opt_.init_n);
    a.v = opt_.init_v;
    if (opt_.backup == Backup::Expected) act_reward_mean_[static_cast<std::size_t>(node.act_begin + node.n_tried)] = 0.0;
    ++node.n_tried;
  }

  // sqrt(log n) and 1 / sqrt(n), the two factors of UCB's bonus, for n < UcbTables::kSize.
  static double sqrt_log_of(const UcbTables& t, int n) {
    return n < UcbTables::kSize ? t.sqrt_log[static_cast<std::size_t>(n)] : std::sqrt(std::log(static_cast<double>(n)));
  }
  static double inverse_sqrt_of(const UcbTables& t, int n) {
    return n < UcbTables::kSize ? t.inverse_sqrt[static_cast<std::size_t>(n)] : 1.0 / std::sqrt(static_cast<double>(n));
  }

  // N(ha) and the UCB factor that goes with it (+infinity while untried).
  void set_visits(ActNode& a, int n) const {
    a.n = n;
    a.inverse_sqrt_n = n > 0 ? inverse_sqrt_of(tables_, n) : std::numeric_limits<double>::infinity();
  }

  // k * n^alpha; the common alpha = 1/2 and alpha = 0 (no widening: POMCP) without a call to pow.
  static double widening_limit(double k, int n, double alpha) {
    if (alpha == 0.5) return k * std::sqrt(static_cast<double>(n));
    if (alpha == 0.0) return k;  // n^0 = 1, also at n = 0
    return k * std::pow(static_cast<double>(n), alpha);
  }

  // ACTION PROG WIDEN, then the UCB choice among tried actions.
  int choose_action(int h) {
    const int total_n = obs_[static_cast<std::size_t>(h)].total_n;
    if (opt_.enable_action_pw) {
      // Once every action is tried, widening could only draw repeats: skip the draw.
      const int tried = obs_[static_cast<std::size_t>(h)].n_tried;
      if (tried < model_.num_actions() && tried <= widening_limit(opt_.k_action, total_n, opt_.alpha_action)) {
        const int a = static_cast<int>(rng_.below(static_cast<std::uint64_t>(model_.num_actions())));
        add_action(h, a);
      }
    } else if (obs_[static_cast<std::size_t>(h)].n_tried == 0) {
      for (int a = 0; a < model_.num_actions(); ++a) append_action(h, a);  // distinct: no repeat to check
    }
    const ObsNode& node = obs_[static_cast<std::size_t>(h)];
    const bool explored = total_n > 1;  // log N(h) > 0
    const double c_sqrt_ltn = explored ? opt_.ucb_c * sqrt_log_of(tables_, total_n) : 0.0;
    if (node.n_tried == 0) return -1;
    const ActNode* acts = act_.data() + node.act_begin;
    // The first best in order, picked by selects rather than branches: which action wins is unpredictable.
    const auto first_best = [&](auto ucb) {
      int best = 0;
      double best_value = ucb(acts[0]);
      for (int i = 1; i < node.n_tried; ++i) {
        const double value = ucb(acts[i]);
        const bool better = value > best_value;
        best = better ? i : best;
        best_value = better ? value : best_value;
      }
      return node.act_begin + best;
    };
    // With a positive bonus and finite values, an untried action's factor of
    // +infinity gives its +infinity: one multiply-add per action, no tests.
    if (c_sqrt_ltn > 0.0 && finite_init_v_) return first_best([&](const ActNode& a) { return a.v + c_sqrt_ltn * a.inverse_sqrt_n; });
    return first_best([&](const ActNode& a) {
      if (a.n == 0) return explored ? std::numeric_limits<double>::infinity() : a.v;
      return a.v + c_sqrt_ltn * a.inverse_sqrt_n;  // c sqrt(log N / n)
    });
  }

  // A child of ha drawn with probability proportional to its generation count.
  int sample_child(int ha) {
    int target = static_cast<int>(rng_.below(static_cast<std::uint64_t>(act_[static_cast<std::size_t>(ha)].n_generated)));
    int c = act_[static_cast<std::size_t>(ha)].first_child;
    for (; c >= 0; c = obs_[static_cast<std::size_t>(c)].next_sibling) {
      target -= obs_[static_cast<std::size_t>(c)].count;
      if (target < 0) return c;
    }
    throw std::logic_error("pomcpow: generation counts out of step");
  }

  double simulate(int h, const State& s, int depth_left) {
    if (model_.is_terminal(s)) return 0.0;
    if (depth_left <= 0) {
      if (opt_.backup == Backup::Expected) return values_[static_cast<std::size_t>(h)].value;  // its leaf value, unused by the backup
      if (!opt_.estimate_at_depth_limit) return 0.0;
      const Leaf<Observation> leaf{h, -1, -1, &obs_[static_cast<std::size_t>(h)].label, 0};
      return estimator_->estimate(s, leaf, rng_);
    }
    const int ha = choose_action(h);
    const int a = act_[static_cast<std::size_t>(ha)].action;
    if (opt_.expand_all_observations && act_[static_cast<std::size_t>(ha)].first_child < 0) expand_all(h, ha, s, depth_left);
    auto step = model_.generate(s, a, rng_);
    const double gamma = model_.discount();
    // The child the generated observation leads to, if it is followed (follow_generated, or
    // expand_all_observations, whose children all exist), or a new one, or -1: a child drawn below.
    int hao = opt_.follow_generated || opt_.expand_all_observations ? find_child(ha, step.observation) : -1;
    bool new_node = false;
    if (hao < 0 && act_[static_cast<std::size_t>(ha)].n_generated <=
                       widening_limit(opt_.k_observation, act_[static_cast<std::size_t>(ha)].n, opt_.alpha_observation)) {
      if (opt_.check_repeat_obs) hao = find_child(ha, step.observation);
      if (hao < 0) {
        hao = new_obs_node(step.observation);
        ObsNode& child = obs_[static_cast<std::size_t>(hao)];
        child.next_sibling = act_[static_cast<std::size_t>(ha)].first_child;
        act_[static_cast<std::size_t>(ha)].first_child = hao;
        new_node = true;
      }
    }
    const bool follow = hao >= 0 && !new_node && (opt_.follow_generated || opt_.expand_all_observations);
    // With expand_all_observations a child's first visit ends the query as a new node's does.
    const bool first_visit = opt_.expand_all_observations && hao >= 0 && obs_[static_cast<std::size_t>(hao)].count == 0;
    if (hao >= 0) {
      ++obs_[static_cast<std::size_t>(hao)].count;
      ++act_[static_cast<std::size_t>(ha)].n_generated;
    }
    if (has_node_rewards_) step.reward = estimator_->node_reward(h, a);
    if (first_visit) {
      push_particle(hao, s, a, step, step.observation);
      return finish(h, ha, step.reward, step.reward + gamma * values_[static_cast<std::size_t>(hao)].leaf_value);
    }
    double total;
    if (new_node) {
      push_particle(hao, s, a, step, step.observation);
      const Leaf<Observation> leaf{hao, h, a, &obs_[static_cast<std::size_t>(hao)].label, depth_left - 1};
      const double leaf_value = estimator_->estimate(step.next, leaf, rng_);
      total = step.reward + gamma * leaf_value;
      if (opt_.backup == Backup::Expected) {
        NodeValue& child = values_[static_cast<std::size_t>(hao)];
        child.probability = estimator_->observation_probability(hao);
        child.leaf_value = child.value = leaf_value;
      }
    } else if (follow && opt_.follow_generated) {
      push_particle(hao, s, a, step, step.observation);
      total = step.reward + gamma * simulate(hao, step.next, depth_left - 1);
    } else {
      if (!follow) hao = sample_child(ha);
      push_particle(hao, s, a, step, obs_[static_cast<std::size_t>(hao)].label);
      const NodeBelief& b = beliefs_[static_cast<std::size_t>(hao)];
      const std::size_t k = b.sample(rng_);
      const State next = b[k].state;
      const double r = has_node_rewards_ ? step.reward : b[k].reward;
      total = r + gamma * simulate(hao, next, depth_left - 1);
    }
    return finish(h, ha, step.reward, total);
  }

  // Adds the generated next state to the belief of child `hao` (labelled `o`),
  // weighted by Z(o | s, a, s'), where a particle may ever be drawn from it.
  void push_particle(int hao, const State& s, int a, const Transition<State, Observation>& step, const Observation& o) {
    if (!keep_particles_) return;
    beliefs_[static_cast<std::size_t>(hao)].push(*arena_, step.next, step.reward, model_.observation_weight(s, a, step.next, o));
  }

  // The backup of one simulation through (h, ha) that earned `reward` and returned `total`.
  double finish(int h, int ha, double reward, double total) {
    const double gamma = model_.discount();
    ++obs_[static_cast<std::size_t>(h)].total_n;
    ActNode& node = act_[static_cast<std::size_t>(ha)];
    set_visits(node, node.n + 1);
    if (opt_.backup == Backup::Sampled) {
      node.v += (total - node.v) / node.n;
    } else {
      // Mean reward, then the probability-weighted values of the children.
      double& reward_mean = act_reward_mean_[static_cast<std::size_t>(ha)];
      reward_mean += (reward - reward_mean) / node.n;
      // Observations not generated yet keep the parent's leaf value.
      double weight = 0.0, sum = 0.0;
      for (int c = node.first_child; c >= 0; c = obs_[static_cast<std::size_t>(c)].next_sibling) {
        const NodeValue& child = values_[static_cast<std::size_t>(c)];
        weight += child.probability;
        sum += child.probability * child.value;
      }
      if (weight < 1.0) sum += (1.0 - weight) * values_[static_cast<std::size_t>(h)].leaf_value;
      else sum /= weight;
      node.v = reward_mean + gamma * sum;
      update_node_value(h);
    }
    return total;
  }

  // Creates every observation child of (h, ha) with its probability and leaf value.
  void expand_all(int h, int ha, const State& s, int depth_left) {
    scratch_observations_.clear();
    estimator_->observations(h, act_[static_cast<std::size_t>(ha)].action, scratch_observations_);
    for (const Observation& o : scratch_observations_) {
      const int hao = new_obs_node(o);
      obs_[static_cast<std::size_t>(hao)].next_sibling = act_[static_cast<std::size_t>(ha)].first_child;
      act_[static_cast<std::size_t>(ha)].first_child = hao;
      const Leaf<Observation> leaf{hao, h, act_[static_cast<std::size_t>(ha)].action, &obs_[static_cast<std::size_t>(hao)].label, depth_left - 1};
      const double value = estimator_->estimate(s, leaf, rng_);
      NodeValue& child = values_[static_cast<std::size_t>(hao)];
      child.probability = estimator_->observation_probability(hao);
      child.leaf_value = child.value = value;
    }
  }

  // V(h) for Backup::Expected: the best value of the actions tried at h (the
  // leaf value until one is), and never below the leaf value when that is the
  // value of a policy the agent could follow (leaf_is_lower_bound).
  void update_node_value(int h) {
    const ObsNode& node = obs_[static_cast<std::size_t>(h)];
    NodeValue& value = values_[static_cast<std::size_t>(h)];
    double best = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < node.n_tried; ++i) {
      const ActNode& a = act_[static_cast<std::size_t>(node.act_begin + i)];
      if (a.n > 0) best = std::max(best, a.v);
    }
    if (best == -std::numeric_limits<double>::infinity() || (opt_.leaf_is_lower_bound && value.leaf_value > best)) best = value.leaf_value;
    value.value = best;
  }

  int best_root_child() const {
    const ObsNode& r = obs_[static_cast<std::size_t>(root_)];
    int best = -1;
    for (int i = 0; i < r.n_tried; ++i) {
      const int ha = r.act_begin + i;
      const ActNode& a = act_[static_cast<std::size_t>(ha)];
      if (a.n == 0) continue;
      if (best < 0) {
        best = ha;
        continue;
      }
      const ActNode& b = act_[static_cast<std::size_t>(best)];
      const bool better = opt_.final_criterion == FinalCriterion::MaxQ ? a.v > b.v : a.n > b.n;
      if (better) best = ha;
    }
    return best;
  }

  const Model& model_;
  PomcpowOptions opt_;
  Rng rng_;
  const UcbTables& tables_ = ucb_tables();  // held, so that UCB does not test a static's guard per visit
  std::vector<ObsNode> obs_;
  std::vector<NodeValue> values_;  // per observation node, Backup::Expected only
  std::vector<ActNode> act_;  // in blocks of num_actions(), one per expanded observation node
  std::vector<double> act_reward_mean_;  // per action node, Backup::Expected only: its mean reward
  // The particles' memory, behind a pointer so that it stays put when the planner moves.
  std::unique_ptr<SearchArena> arena_ = std::make_unique<SearchArena>();
  std::unique_ptr<SearchArena> spare_arena_ = std::make_unique<SearchArena>();  // reuse_tree: where the kept particles go
  std::vector<NodeBelief> beliefs_;
  int root_ = 0;
  int queries_ = 0;
  bool needs_reset_ = true;  // the tree and the estimator must be cleared before the next search
  Estimator* estimator_ = nullptr;
  bool has_node_rewards_ = false;  // estimator_->has_node_rewards(), asked once per search
  // Particles are drawn only by POMCPOW's descent into a child other than the
  // generated observation's; POMCP's settings (follow_generated, and every
  // observation its own child) never do, so they keep none.
  const bool keep_particles_ = !(opt_.follow_generated && std::isinf(opt_.k_observation) && opt_.alpha_observation == 0.0);
  const bool finite_init_v_ = std::isfinite(opt_.init_v);  // then every Q(ha) is finite (rewards are)
  std::vector<Observation> scratch_observations_;
  std::size_t dropped_ = 0;  // nodes dropped by keep_subtree since the last clear
  std::vector<int> scratch_obs_ids_, scratch_act_ids_, scratch_stack_;
};

}  // namespace hublab::planner
