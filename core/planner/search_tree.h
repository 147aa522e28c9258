// POMCPOW's search tree as storage: observation nodes h and action nodes ha
// in flat vectors indexed by node id, each observation node's weighted
// particle belief, the backup's data per observation node (NodeValue) and per
// action node (ActionValue), the leaf estimator's payload per observation node
// (Payload), tree reuse (keep the subtree below what happened, renumbered,
// with all of it) and the memory it takes. It knows nothing of UCB or of backups; the search
// (planner/pomcpow.h) gives the numbers meaning.
//
// Layout, chosen by measurement (docs/PERFORMANCE.md): an expanded
// observation node's action nodes are one contiguous block of num_actions
// slots, so choosing among them walks adjacent memory; an action node's
// observation children are a linked list through next_sibling; particles
// live in a per-search bump arena that is reused between searches, and a
// reused tree's kept particles move into a spare arena at each step so that
// memory follows what the tree holds.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "planner/search_arena.h"
#include "planner/tree_size.h"
#include "planner/weighted_particles.h"

namespace hublab::planner {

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

template <class State, class Observation, class NodeValue, class ActionValue, class Payload>
class SearchTree {
 public:
  struct ObsNode {
    int total_n = 0;         // N(h)
    int count = 0;           // M(hao): times generated
    int next_sibling = -1;   // next child of the same action node
    int act_begin = -1;      // this node's block of num_actions() slots, once it has an action
    int n_tried = 0;         // its action nodes: act_begin .. act_begin + n_tried - 1
    Observation label{};
  };
  struct ActNode {  // doubles first: 32 bytes, two to a cache line
    double v = 0.0;            // Q(ha)
    double inverse_sqrt_n = std::numeric_limits<double>::infinity();  // 1 / sqrt(N(ha)), kept with N(ha): UCB's factor
    int n = 0;                 // N(ha)
    int action = 0;
    int first_child = -1;      // observation children, linked through next_sibling
    int n_generated = 0;       // |C(ha)| counted with repeats, as POMCPOW.jl's generated list
  };
  using Particles = WeightedParticles<State>;  // the weighted particle belief of one observation node

  // `keep_particles`: whether nodes hold particle beliefs (a search that never
  // draws from them keeps none).
  SearchTree(int num_actions, bool keep_particles) : actions_(static_cast<std::size_t>(num_actions)), keep_particles_(keep_particles) {
    clear();
  }
  // The particles' states are destroyed before their arenas.
  ~SearchTree() {
    for (auto& b : particles_) b.destroy();
  }
  SearchTree(SearchTree&&) = default;  // the moved-from tree keeps no particles

  int root() const { return root_; }
  ObsNode& obs(int h) { return obs_[static_cast<std::size_t>(h)]; }
  const ObsNode& obs(int h) const { return obs_[static_cast<std::size_t>(h)]; }
  ActNode& act(int ha) { return act_[static_cast<std::size_t>(ha)]; }
  const ActNode& act(int ha) const { return act_[static_cast<std::size_t>(ha)]; }
  NodeValue& value(int h) { return node_values_[static_cast<std::size_t>(h)]; }
  ActionValue& action_value(int ha) { return action_values_[static_cast<std::size_t>(ha)]; }
  Payload& payload(int h) { return payloads_[static_cast<std::size_t>(h)]; }
  const Payload& payload(int h) const { return payloads_[static_cast<std::size_t>(h)]; }
  const Particles& particles(int h) const { return particles_[static_cast<std::size_t>(h)]; }
  // The action nodes of h, in the order tried.
  const ActNode* actions_of(int h) const { return act_.data() + obs(h).act_begin; }
  // Every node's payload in id order (the root's first after a clear or compaction).
  std::span<Payload> payloads() { return {payloads_.data(), payloads_.size()}; }

  std::size_t size() const { return obs_.size(); }
  // Observation nodes created since the last clear, dropped ones included (the memory budget's count).
  std::size_t created() const { return obs_.size() + dropped_; }

  // Empties the tree: one root node with the default label; the particles'
  // memory is reused from the arena's start.
  void clear() {
    obs_.clear();
    node_values_.clear();
    payloads_.clear();
    act_.clear();
    action_values_.clear();
    dropped_ = 0;
    for (auto& b : particles_) b.destroy();
    arena_->reset();
    root_ = add_node(Observation{});
  }

  // A new observation node labelled `label`, linked as ha's first child (ha = -1: unlinked).
  int add_child(int ha, const Observation& label) {
    const int id = add_node(label);
    if (ha >= 0) {
      obs(id).next_sibling = act(ha).first_child;
      act(ha).first_child = id;
    }
    return id;
  }

  // Appends action node `a` to h's block (created with h's first action) and returns its id.
  int append_action(int h, const ActNode& a) {
    ObsNode& node = obs(h);
    if (node.act_begin < 0) {  // the node's first action: its block, contiguous so that choosing walks adjacent nodes
      node.act_begin = static_cast<int>(act_.size());
      act_.resize(act_.size() + actions_);
      if constexpr (kActionValue) action_values_.resize(act_.size());
    }
    const int ha = node.act_begin + node.n_tried;
    act(ha) = a;
    if constexpr (kActionValue) action_value(ha) = ActionValue{};
    ++node.n_tried;
    return ha;
  }

  int find_action(int h, int action) const {
    const ObsNode& node = obs(h);
    for (int i = 0; i < node.n_tried; ++i)
      if (act(node.act_begin + i).action == action) return node.act_begin + i;
    return -1;
  }

  int find_child(int ha, const Observation& o) const {
    for (int c = act(ha).first_child; c >= 0; c = obs(c).next_sibling)
      if (obs(c).label == o) return c;
    return -1;
  }

  // Adds a particle of weight w to node h's belief (a tree that keeps particles only).
  void push_particle(int h, const State& s, double reward, double w) { particles_[static_cast<std::size_t>(h)].push(*arena_, s, reward, w); }
  bool keeps_particles() const { return keep_particles_; }

  // Tree reuse: the subtree below observation node h becomes the tree,
  // renumbered from 0 in creation order (the rest is unreachable and dropped,
  // so memory follows what the tree uses), with every node's data, action
  // data and particles. The budget's count still includes the dropped nodes.
  void keep_subtree(int h) {
    std::vector<int>& new_obs = scratch_obs_ids_;
    new_obs.assign(obs_.size(), -1);
    std::vector<int>& stack = scratch_stack_;
    stack.assign(1, h);
    while (!stack.empty()) {  // mark what is reachable
      const int o = stack.back();
      stack.pop_back();
      new_obs[static_cast<std::size_t>(o)] = 0;
      const ObsNode& node = obs(o);
      for (int i = 0; i < node.n_tried; ++i)
        for (int c = act(node.act_begin + i).first_child; c >= 0; c = obs(c).next_sibling) stack.push_back(c);
    }
    // New ids in creation order: every kept node moves to a lower or equal id, so one forward pass moves them.
    int n_obs = 0;
    for (int& id : new_obs)
      if (id == 0) id = n_obs++;
    const auto remap = [](const std::vector<int>& ids, int id) { return id < 0 ? -1 : ids[static_cast<std::size_t>(id)]; };
    // Action blocks likewise, in their order in act_ (a node gets its block when first expanded).
    std::vector<int>& owner = scratch_act_ids_;  // the observation node of each block
    owner.assign(act_.size() / actions_, -1);
    for (std::size_t o = 0; o < obs_.size(); ++o)
      if (obs_[o].act_begin >= 0) owner[static_cast<std::size_t>(obs_[o].act_begin) / actions_] = static_cast<int>(o);
    std::size_t n_blocks = 0;
    for (std::size_t b = 0; b < owner.size(); ++b) {
      const int o = owner[b];
      if (o < 0 || new_obs[static_cast<std::size_t>(o)] < 0) continue;
      ObsNode& node = obs(o);
      const std::size_t to = n_blocks++ * actions_;
      for (int i = 0; i < node.n_tried; ++i) {
        ActNode a = act_[b * actions_ + static_cast<std::size_t>(i)];
        a.first_child = remap(new_obs, a.first_child);
        act_[to + static_cast<std::size_t>(i)] = a;
        if constexpr (kActionValue) action_values_[to + static_cast<std::size_t>(i)] = action_values_[b * actions_ + static_cast<std::size_t>(i)];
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
      if constexpr (kNodeValue) node_values_[t] = node_values_[o];
      if constexpr (kPayload)
        if (t != o) payloads_[t] = std::move(payloads_[o]);  // a payload may own memory: never moved onto itself
    }
    if (keep_particles_) compact_particles(new_obs);
    dropped_ += obs_.size() - static_cast<std::size_t>(n_obs);
    obs_.resize(static_cast<std::size_t>(n_obs));
    if constexpr (kNodeValue) node_values_.resize(obs_.size());
    if constexpr (kPayload) payloads_.resize(obs_.size());
    act_.resize(n_blocks * actions_);
    if constexpr (kActionValue) action_values_.resize(act_.size());
    root_ = 0;
  }

  // The root's tried actions with their visits and values, the most visited
  // path, and the tree's size (`queries`: the last search's).
  TreeSummary summary(int queries) const {
    TreeSummary t;
    t.queries = queries;
    t.observation_nodes = obs_.size();
    for (const ObsNode& node : obs_) t.action_nodes += static_cast<std::size_t>(node.n_tried);
    const ObsNode& r = obs(root_);
    for (int i = 0; i < r.n_tried; ++i) {
      const ActNode& a = act(r.act_begin + i);
      t.root.push_back({a.action, a.n, a.v});
    }
    for (int h = root_; h >= 0;) {  // follow the most visited action, then observation
      int best = -1;
      const ObsNode& node = obs(h);
      for (int i = 0; i < node.n_tried; ++i) {
        const int ha = node.act_begin + i;
        if (best < 0 || act(ha).n > act(best).n) best = ha;
      }
      if (best < 0 || act(best).n == 0) break;
      t.best_path.push_back(act(best).action);
      int next = -1;
      for (int c = act(best).first_child; c >= 0; c = obs(c).next_sibling)
        if (next < 0 || obs(c).total_n > obs(next).total_n) next = c;
      h = next;
    }
    return t;
  }

  // The bytes a tree of size `t` takes: the node vectors (a block of
  // num_actions action nodes per expanded observation node) at the capacity
  // doubling gives them (the next power of two), and the particles (a state,
  // a reward and a weight each) in the arena: beliefs grown by doubling leave
  // up to as much again behind, and the arena's blocks double too; with
  // `reuse_tree` a second arena takes the kept particles at each step.
  static double memory_bytes(const TreeSize& t, int num_actions, bool reuse_tree) {
    const auto capacity = [](double n) { return std::exp2(std::ceil(std::log2(std::max(n, 1.0)))); };
    const double nodes = t.observation_nodes;
    const double blocks = std::min(nodes, t.action_nodes);  // a node's block comes with its first action node
    const double node_data = (kNodeValue ? sizeof(NodeValue) : 0.0) + (kPayload ? sizeof(Payload) : 0.0);
    const double action_data = kActionValue ? sizeof(ActionValue) : 0.0;
    return capacity(nodes) * (sizeof(ObsNode) + node_data + sizeof(Particles)) + capacity(blocks * num_actions) * (sizeof(ActNode) + action_data) +
           (reuse_tree ? 2.0 : 1.0) * (4.0 * t.particles * static_cast<double>(Particles::bytes_per_particle) +
                                       static_cast<double>(SearchArena::kFirstBlock));
  }

 private:
  static constexpr bool kNodeValue = !std::is_empty_v<NodeValue>;
  static constexpr bool kActionValue = !std::is_empty_v<ActionValue>;
  static constexpr bool kPayload = !std::is_empty_v<Payload>;

  int add_node(const Observation& label) {
    const int id = static_cast<int>(obs_.size());
    ObsNode node;
    node.label = label;
    obs_.push_back(node);
    if constexpr (kNodeValue) node_values_.emplace_back();
    if constexpr (kPayload) payloads_.emplace_back();
    // Slots past the tree are empty: clear() and compact_particles() empty them.
    if (keep_particles_ && particles_.size() < obs_.size()) particles_.emplace_back();
    return id;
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
      const Particles moved = new_obs[o] < 0 ? Particles{} : particles_[o].copy_into(*spare_arena_);
      particles_[o].destroy();
      if (new_obs[o] >= 0) particles_[static_cast<std::size_t>(new_obs[o])] = moved;
    }
    std::swap(arena_, spare_arena_);
  }

  std::size_t actions_;  // slots per action block
  bool keep_particles_;
  std::vector<ObsNode> obs_;
  std::vector<NodeValue> node_values_;    // per observation node (none when NodeValue is empty)
  std::vector<Payload> payloads_;         // per observation node (none when Payload is empty)
  std::vector<ActNode> act_;              // in blocks of actions_, one per expanded observation node
  std::vector<ActionValue> action_values_;  // per action node (none when ActionValue is empty)
  // The particles' memory, behind a pointer so that it stays put when the tree moves.
  std::unique_ptr<SearchArena> arena_ = std::make_unique<SearchArena>();
  std::unique_ptr<SearchArena> spare_arena_ = std::make_unique<SearchArena>();  // reuse: where the kept particles go
  std::vector<Particles> particles_;
  int root_ = 0;
  std::size_t dropped_ = 0;  // nodes dropped by keep_subtree since the last clear
  std::vector<int> scratch_obs_ids_, scratch_act_ids_, scratch_stack_;
};

}  // namespace hublab::planner
