// Exact posteriors of many histories at once, each stored in a numbered slot
// and derived from another slot's by one Bayes update: the posterior of every
// node of a search tree (slot = node id), or of every one-step outcome (the
// myopic policy). This is what lets ATS value information correctly: a leaf is
// judged by what the agent would know after that history, not by a sampled state.
//
// Memory: |U| + K * D + (K + 1) * N + K doubles per node, allocated in chunks
// as nodes are first used (never one block that doubles: a growing vector
// would briefly hold the old and the new copy of every posterior). Answer
// likelihoods are tabulated once per teacher and (winner, loser) pair, so an
// update is a multiply and a sum. memory_bytes() gives the total in advance.
#pragma once

#include <memory>
#include <vector>

#include "belief/product_belief.h"
#include "model/hub_model.h"

namespace hublab {

class HistoryPosteriors {
 public:
  explicit HistoryPosteriors(const HubModel& model);

  // The bytes a HistoryPosteriors takes once `nodes` slots are in use, from
  // the grid's counts alone, so that a run can be sized before it starts.
  static double memory_bytes(const GridCounts& grid, double nodes);

  // Doubles stored per node.
  std::size_t stride() const { return stride_; }
  // Forgets every node; `root` then holds `belief`.
  void reset(int root, const ProductBelief& belief);
  // Makes `node` the root without forgetting (tree reuse): its posterior must exist.
  void set_root(int root);
  // Computes the posterior of `node` from its parent's and the step (action, o),
  // and returns the observation's predictive probability under the parent,
  // without the query profile's and teacher choice's factors: P(item) for a
  // pull, P(label | pair, teacher) for a query. Throws std::domain_error if the
  // observation is impossible under the parent.
  double derive(int node, int parent, int action, const Observation& o);
  // The same, but an impossible observation returns 0 (and leaves `node`
  // unknown) instead of throwing: for enumerating every outcome.
  double try_derive(int node, int parent, int action, const Observation& o);
  bool has(int node) const { return node < static_cast<int>(known_.size()) && known_[static_cast<std::size_t>(node)]; }

  // E[u . d_k] of every arm under the node's posterior; their maximum and the
  // (lowest) arm attaining it.
  const double* arm_values(int node) const {
    return chunk_of(node) + static_cast<std::size_t>(node) % nodes_per_chunk_ * stride_ + values_offset_;
  }
  double greedy_value(int node) const { return greedy_value_[static_cast<std::size_t>(node)]; }
  int greedy_arm(int node) const { return greedy_arm_[static_cast<std::size_t>(node)]; }

 private:
  void ensure(int node);
  void update_mean_utility(int node);
  void update_mean_distribution(int node, int arm);
  void evaluate(int node);
  double* block(int node) { return chunk_of(node) + static_cast<std::size_t>(node) % nodes_per_chunk_ * stride_; }
  double* chunk_of(int node) const { return chunks_[static_cast<std::size_t>(node) / nodes_per_chunk_].get(); }

  const HubModel& model_;
  std::size_t nu_, nd_, stride_ = 0;
  int items_, arms_;
  std::vector<double> answer_likelihood_;  // [(teacher * N + winner) * N + loser][v]
  std::vector<double> item_likelihood_;    // [item][d] = d(item)
  std::vector<std::unique_ptr<double[]>> chunks_;  // nodes_per_chunk_ slots of stride_ doubles each
  std::size_t nodes_per_chunk_ = 1;
  std::vector<char> known_;
  std::size_t mean_u_offset_ = 0, mean_d_offset_ = 0, values_offset_ = 0;
  std::vector<double> greedy_value_;
  std::vector<int> greedy_arm_;
};

}  // namespace hublab
