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
// The pieces, a file each: the model concept (planner/pomdp_model.h: a
// number of actions, a discount, a terminal test, a generative step and
// observation weights; planner/tiger_pomdp.h holds a second, non-HUB model),
// the leaf estimator that values new nodes and may keep a payload per node
// (planner/leaf_estimator.h), the tree as storage with tree reuse and its
// memory (planner/search_tree.h, flat vectors indexed by node id, particles
// in an arena reused between searches, so steady-state planning allocates
// nothing), the backup rule, a compile-time choice (planner/backups.h:
// SampledBackup as above, or ExpectedBackup), UCB's tables (planner/ucb.h),
// and every option with its default (planner/pomcpow_options.h). This file
// is the search. One seeded random stream per planner; the model and the
// estimator draw from it.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "planner/backups.h"
#include "planner/leaf_estimator.h"
#include "planner/pomcpow_options.h"
#include "planner/pomdp_model.h"
#include "planner/search_tree.h"
#include "planner/tree_size.h"
#include "planner/ucb.h"
#include "random/rng.h"

namespace hublab::planner {

template <class Model, class Backup = SampledBackup, class Payload = NoPayload>
class Pomcpow {
  static_assert(check_generative_pomdp<Model>());

 public:
  using State = typename Model::State;
  using Observation = typename Model::Observation;
  using Estimator = LeafEstimator<State, Observation, Payload>;
  using Tree = SearchTree<State, Observation, typename Backup::NodeValue, typename Backup::ActionValue, Payload>;

  // Keeps a reference to `model`, which must outlive the planner.
  Pomcpow(const Model& model, PomcpowOptions options)
      : model_(model), opt_(std::move(options)), rng_(opt_.seed), tree_(model.num_actions(), keeps_particles(opt_)) {
    if (opt_.tree_queries < 0) throw std::invalid_argument("pomcpow: tree_queries must be >= 0");
    if (opt_.clock_check_interval < 1) throw std::invalid_argument("pomcpow: clock_check_interval must be >= 1");
    if (std::isfinite(opt_.max_time) && !opt_.clock) throw std::invalid_argument("pomcpow: max_time needs a clock");
    if (opt_.expand_all_observations && !Backup::kExpected) throw std::invalid_argument("pomcpow: expand_all_observations needs ExpectedBackup");
  }

  // Searches from the root belief, drawn from by `sample_root(rng)`, and
  // returns the action to take.
  template <class RootSampler>
  int plan(RootSampler&& sample_root, Estimator& estimator) {
    estimator_ = &estimator;
    has_node_rewards_ = estimator.has_node_rewards();
    if (Backup::kExpected && !estimator.has_observation_probabilities())
      throw std::invalid_argument("pomcpow: ExpectedBackup needs observation probabilities from the estimator");
    if (opt_.expand_all_observations && !estimator.enumerates_observations())
      throw std::invalid_argument("pomcpow: expand_all_observations needs an enumerating estimator");
    if (needs_reset_ || !opt_.reuse_tree || tree_.created() >= opt_.max_observation_nodes / 2) {
      tree_.clear();
      estimator.clear(*payload_of(tree_.root()));
      needs_reset_ = false;
    }
    const double start = std::isfinite(opt_.max_time) ? opt_.clock() : 0.0;
    const int depth = planning_depth();
    const int root = tree_.root();
    queries_ = 0;
    try {
      if constexpr (Backup::kExpected) {
        if (tree_.obs(root).total_n == 0) {
          // The root's own leaf value stands in for observations not generated yet.
          auto& r = tree_.value(root);
          r.leaf_value = r.value = estimator.estimate(sample_root(rng_), leaf_at(root, depth), rng_);
        }
      }
      for (int i = 0; i < opt_.tree_queries; ++i) {
        if (tree_.created() >= opt_.max_observation_nodes) break;  // the memory budget
        if (std::isfinite(opt_.max_time) && i % opt_.clock_check_interval == 0 && i > 0 && opt_.clock() - start >= opt_.max_time) break;
        const State s = sample_root(rng_);
        if (model_.is_terminal(s)) continue;
        simulate(root, s, depth);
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
    return tree_.act(best).action;
  }

  // With reuse_tree: the subtree below (action, observation) becomes the
  // tree (SearchTree::keep_subtree), or the tree is cleared if that branch
  // was never built. The budget still counts every node created since the
  // last clear, as if none were dropped: searches are the same.
  void advance(int action, const Observation& observation) {
    if (!opt_.reuse_tree) return;
    const int ha = tree_.find_action(tree_.root(), action);
    const int hao = ha < 0 ? -1 : tree_.find_child(ha, observation);
    if (hao < 0) {
      needs_reset_ = true;  // the next plan() starts afresh
      return;
    }
    tree_.keep_subtree(hao);
    if (estimator_) estimator_->compacted(tree_.payloads());
  }

  TreeSummary summary() const { return tree_.summary(queries_); }
  const Tree& tree() const { return tree_; }
  Rng& rng() { return rng_; }
  const PomcpowOptions& options() const { return opt_; }

  // The depth simulations start with: max_depth, limited by eps when gamma < 1.
  int planning_depth() const { return planner::planning_depth(opt_, model_.discount()); }
  // The bytes a tree of size `t` takes (SearchTree::memory_bytes).
  static double memory_bytes(const TreeSize& t, int num_actions, bool reuse_tree) { return Tree::memory_bytes(t, num_actions, reuse_tree); }

 private:
  using ActNode = typename Tree::ActNode;

  // Particles are drawn only by POMCPOW's descent into a child other than the
  // generated observation's; POMCP's settings (follow_generated, and every
  // observation its own child) never do, so they keep none.
  static bool keeps_particles(const PomcpowOptions& o) {
    return !(o.follow_generated && std::isinf(o.k_observation) && o.alpha_observation == 0.0);
  }

  // Node h's payload (a shared empty one when the estimator keeps none: it is not stored).
  Payload* payload_of(int h) {
    if constexpr (std::is_empty_v<Payload>) {
      static Payload none;
      return &none;
    } else {
      return &tree_.payload(h);
    }
  }
  // An existing node valued as a leaf (at the depth limit, or the root): no parent.
  Leaf<Observation, Payload> leaf_at(int h, int depth_left) { return {h, -1, -1, &tree_.obs(h).label, depth_left, payload_of(h), nullptr}; }

  // N(ha) and the UCB factor that goes with it (+infinity while untried).
  void set_visits(ActNode& a, int n) const {
    a.n = n;
    a.inverse_sqrt_n = n > 0 ? inverse_sqrt_of(tables_, n) : std::numeric_limits<double>::infinity();
  }

  void add_action(int h, int action) {
    if (tree_.obs(h).n_tried >= model_.num_actions()) return;  // only repeats can be left
    if (opt_.check_repeat_act && tree_.find_action(h, action) >= 0) return;
    append_action(h, action);
  }
  void append_action(int h, int action) {
    ActNode a;
    a.action = action;
    set_visits(a, opt_.init_n);
    a.v = opt_.init_v;
    tree_.append_action(h, a);
  }

  // k * n^alpha; the common alpha = 1/2 and alpha = 0 (no widening: POMCP) without a call to pow.
  static double widening_limit(double k, int n, double alpha) {
    if (alpha == 0.5) return k * std::sqrt(static_cast<double>(n));
    if (alpha == 0.0) return k;  // n^0 = 1, also at n = 0
    return k * std::pow(static_cast<double>(n), alpha);
  }

  // ACTION PROG WIDEN, then the UCB choice among tried actions.
  int choose_action(int h) {
    const int total_n = tree_.obs(h).total_n;
    if (opt_.enable_action_pw) {
      // Once every action is tried, widening could only draw repeats: skip the draw.
      const int tried = tree_.obs(h).n_tried;
      if (tried < model_.num_actions() && tried <= widening_limit(opt_.k_action, total_n, opt_.alpha_action)) {
        const int a = static_cast<int>(rng_.below(static_cast<std::uint64_t>(model_.num_actions())));
        add_action(h, a);
      }
    } else if (tree_.obs(h).n_tried == 0) {
      for (int a = 0; a < model_.num_actions(); ++a) append_action(h, a);  // distinct: no repeat to check
    }
    const auto& node = tree_.obs(h);
    const bool explored = total_n > 1;  // log N(h) > 0
    const double c_sqrt_ltn = explored ? opt_.ucb_c * sqrt_log_of(tables_, total_n) : 0.0;
    if (node.n_tried == 0) return -1;
    const ActNode* acts = tree_.actions_of(h);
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
    int target = static_cast<int>(rng_.below(static_cast<std::uint64_t>(tree_.act(ha).n_generated)));
    for (int c = tree_.act(ha).first_child; c >= 0; c = tree_.obs(c).next_sibling) {
      target -= tree_.obs(c).count;
      if (target < 0) return c;
    }
    throw std::logic_error("pomcpow: generation counts out of step");
  }

  double simulate(int h, const State& s, int depth_left) {
    if (model_.is_terminal(s)) return 0.0;
    if (depth_left <= 0) {
      if constexpr (Backup::kExpected) return tree_.value(h).value;  // its leaf value, unused by the backup
      if (!opt_.estimate_at_depth_limit) return 0.0;
      return estimator_->estimate(s, leaf_at(h, 0), rng_);
    }
    const int ha = choose_action(h);
    const int a = tree_.act(ha).action;
    if (opt_.expand_all_observations && tree_.act(ha).first_child < 0) expand_all(h, ha, s, depth_left);
    auto step = model_.generate(s, a, rng_);
    const double gamma = model_.discount();
    // The child the generated observation leads to, if it is followed (follow_generated, or
    // expand_all_observations, whose children all exist), or a new one, or -1: a child drawn below.
    int hao = opt_.follow_generated || opt_.expand_all_observations ? tree_.find_child(ha, step.observation) : -1;
    bool new_node = false;
    if (hao < 0 && tree_.act(ha).n_generated <= widening_limit(opt_.k_observation, tree_.act(ha).n, opt_.alpha_observation)) {
      if (opt_.check_repeat_obs) hao = tree_.find_child(ha, step.observation);
      if (hao < 0) {
        hao = tree_.add_child(ha, step.observation);
        new_node = true;
      }
    }
    const bool follow = hao >= 0 && !new_node && (opt_.follow_generated || opt_.expand_all_observations);
    // With expand_all_observations a child's first visit ends the query as a new node's does.
    const bool first_visit = opt_.expand_all_observations && hao >= 0 && tree_.obs(hao).count == 0;
    if (hao >= 0) {
      ++tree_.obs(hao).count;
      ++tree_.act(ha).n_generated;
    }
    if (has_node_rewards_) step.reward = estimator_->node_reward(*payload_of(h), a);
    if constexpr (Backup::kExpected) {
      if (first_visit) {
        push_particle(hao, s, a, step, step.observation);
        return finish(h, ha, step.reward, step.reward + gamma * tree_.value(hao).leaf_value);
      }
    }
    double total;
    if (new_node) {
      push_particle(hao, s, a, step, step.observation);
      const double leaf_value = estimator_->estimate(step.next, new_leaf(hao, h, a, depth_left - 1), rng_);
      total = step.reward + gamma * leaf_value;
      if constexpr (Backup::kExpected) set_leaf_value(hao, leaf_value);
    } else if (follow && opt_.follow_generated) {
      push_particle(hao, s, a, step, step.observation);
      total = step.reward + gamma * simulate(hao, step.next, depth_left - 1);
    } else {
      if (!follow) hao = sample_child(ha);
      push_particle(hao, s, a, step, tree_.obs(hao).label);
      const auto& b = tree_.particles(hao);
      const std::size_t k = b.sample(rng_);
      const State next = b[k].state;
      const double r = has_node_rewards_ ? step.reward : b[k].reward;
      total = r + gamma * simulate(hao, next, depth_left - 1);
    }
    return finish(h, ha, step.reward, total);
  }

  // The new observation node hao, reached from h by action a, as a leaf to value.
  Leaf<Observation, Payload> new_leaf(int hao, int h, int a, int depth_left) {
    return {hao, h, a, &tree_.obs(hao).label, depth_left, payload_of(hao), payload_of(h)};
  }

  // ExpectedBackup: a new child's probability (from the estimator) and leaf value.
  void set_leaf_value(int hao, double leaf_value) {
    auto& child = tree_.value(hao);
    child.probability = estimator_->observation_probability(*payload_of(hao));
    child.leaf_value = child.value = leaf_value;
  }
  // Adds the generated next state to the belief of child `hao` (labelled `o`),
  // weighted by Z(o | s, a, s'), where a particle may ever be drawn from it.
  void push_particle(int hao, const State& s, int a, const Transition<State, Observation>& step, const Observation& o) {
    if (!tree_.keeps_particles()) return;
    tree_.push_particle(hao, step.next, step.reward, model_.observation_weight(s, a, step.next, o));
  }

  // The backup of one simulation through (h, ha) that earned `reward` and returned `total`.
  double finish(int h, int ha, double reward, double total) {
    ++tree_.obs(h).total_n;
    ActNode& node = tree_.act(ha);
    set_visits(node, node.n + 1);
    Backup::update(tree_, h, ha, reward, total, model_.discount(), opt_);
    return total;
  }

  // Creates every observation child of (h, ha) with its probability and leaf value.
  void expand_all(int h, int ha, const State& s, int depth_left) {
    scratch_observations_.clear();
    const int action = tree_.act(ha).action;
    estimator_->observations(*payload_of(h), action, scratch_observations_);
    for (const Observation& o : scratch_observations_) {
      const int hao = tree_.add_child(ha, o);
      const double value = estimator_->estimate(s, new_leaf(hao, h, action, depth_left - 1), rng_);
      if constexpr (Backup::kExpected) set_leaf_value(hao, value);
    }
  }

  int best_root_child() const {
    const auto& r = tree_.obs(tree_.root());
    int best = -1;
    for (int i = 0; i < r.n_tried; ++i) {
      const int ha = r.act_begin + i;
      const ActNode& a = tree_.act(ha);
      if (a.n == 0) continue;
      if (best < 0) {
        best = ha;
        continue;
      }
      const ActNode& b = tree_.act(best);
      const bool better = opt_.final_criterion == FinalCriterion::MaxQ ? a.v > b.v : a.n > b.n;
      if (better) best = ha;
    }
    return best;
  }

  const Model& model_;
  PomcpowOptions opt_;
  Rng rng_;
  const UcbTables& tables_ = ucb_tables();  // held, so that UCB does not test a static's guard per visit
  Tree tree_;
  int queries_ = 0;
  bool needs_reset_ = true;  // the tree and the estimator must be cleared before the next search
  Estimator* estimator_ = nullptr;
  bool has_node_rewards_ = false;  // estimator_->has_node_rewards(), asked once per search
  const bool finite_init_v_ = std::isfinite(opt_.init_v);  // then every Q(ha) is finite (rewards are)
  std::vector<Observation> scratch_observations_;
};

}  // namespace hublab::planner
