// Exact posteriors of many histories at once, each in a numbered slot (a
// handle) and derived from another slot's by one Bayes update: the posterior
// of every node of a search tree (each tree node holds its handle in its
// payload: ats/leaf_values.h), or of every one-step outcome (the myopic
// policy). "Node" below means such a slot. This is what lets ATS value information correctly: a
// leaf is judged by what the agent would know after that history, not by a
// sampled state.
//
// The belief is a product of independent factors, the utility weights (|U|)
// and one weight vector per arm (D each), and one observation changes one
// factor: a pull its arm's, a query the utility factor. So a node stores the
// posterior means (E[u], each E[d_k], the arm values E[u . d_k]: (K + 1) N + K
// doubles) and refers to its factors by block id, sharing every unchanged one
// with its parent. Its own changed factor is computed, used for the means and
// dropped; it is stored only when the node becomes a parent (computed again
// from the parent's, the same arithmetic, so the same bits). A search tree's
// leaves, most of its nodes, then cost a few hundred bytes each, and an inner
// node one factor, not |U| + K D doubles.
//
// Answer likelihoods depend on v only through the utility values of the two
// items (and, for a teacher of unknown rationality, the beta candidate v
// names): they are read from the model's AnswerTable, and each utility
// hypothesis's value indices are stored once (|U| N small integers, plus |U|
// per unknown teacher), so no table grows with |U| times the pairs.
//
// On large grids a query's outcomes take their posterior means from
// marginals of the parent's utility weights (belief/query_marginals.h),
// computed once per utility factor and kept for the last few factors used:
// every answer of every teacher then costs a few thousand products instead
// of a pass over |U|. The means are the same up to rounding; where the grid
// is too small for that to pay they are the direct pass's, bit for bit.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "belief/chunked_slots.h"
#include "belief/product_belief.h"
#include "belief/query_marginals.h"
#include "model/hub_model.h"

namespace hublab {

// The bytes a HistoryPosteriors for `scenario` spends on summaries of query
// outcomes under `summaries`, its query actions having `outcomes` outcomes
// each (0 where none are used), from the scenario alone.
double query_summary_bytes(const Scenario& scenario, double outcomes, QuerySummaries summaries = QuerySummaries::Auto);

class HistoryPosteriors {
 public:
  // factor_budget_bytes: the most bytes of stored factors (the root's K + 1
  // are always stored, beyond it). Past it a parent's changed factor is not
  // stored, and whoever needs it computes it again down the chain from the
  // nearest stored ancestor's: the same arithmetic, so the same bits (every
  // result is the same at any budget), at the price of that chain's updates.
  // summaries: whether query outcomes are derived from marginals (above).
  explicit HistoryPosteriors(const HubModel& model, double factor_budget_bytes = std::numeric_limits<double>::infinity(),
                             QuerySummaries summaries = QuerySummaries::Auto);

  // The bytes a HistoryPosteriors takes with `nodes` nodes of which `parents`
  // were derived from (they store a factor), under `factor_budget_bytes`,
  // with chains of at most `depth` nodes from a stored factor, from the grid's
  // counts alone, so that a run can be sized before it starts.
  // The summaries of query outcomes are not included: query_summary_bytes().
  static double memory_bytes(const GridCounts& grid, double nodes, double parents,
                             double factor_budget_bytes = std::numeric_limits<double>::infinity(), double depth = 0.0);

  // Forgets every node; `root` then holds `belief`.
  void reset(int root, const ProductBelief& belief);
  // Tree reuse: keeps only the nodes with new_id[old] >= 0, renumbered to
  // new_id[old] <= old in the same order; the one renumbered 0 is the new root
  // (its posterior must exist). Factors no kept node refers to are dropped.
  void compact(const std::vector<int>& new_id);
  // Computes the posterior of `node` from its parent's and the step (action, o),
  // and returns the observation's predictive probability under the parent,
  // without the query profile's and teacher choice's factors: P(item) for a
  // pull, P(label | pair, teacher) for a query. Throws std::domain_error if the
  // observation is impossible under the parent.
  double derive(int node, int parent, int action, const Observation& o);
  // The same, but an impossible observation returns 0 (and leaves `node`
  // unknown) instead of throwing: for enumerating every outcome.
  double try_derive(int node, int parent, int action, const Observation& o);
  bool has(int node) const { return node < static_cast<int>(nodes_.size()) && nodes_[static_cast<std::size_t>(node)].known; }

  // E[u . d_k] of every arm under the node's posterior; their maximum and the
  // (lowest) arm attaining it.
  const double* arm_values(int node) const { return stats_[static_cast<std::size_t>(node)] + values_offset_; }
  double greedy_value(int node) const { return nodes_[static_cast<std::size_t>(node)].greedy_value; }
  int greedy_arm(int node) const { return nodes_[static_cast<std::size_t>(node)].greedy_arm; }

  // How many utility factors' summaries are kept (the least recently used replaced).
  static constexpr std::size_t kCachedSummaries = 8;
  // Whether query outcomes come from marginals (QuerySummaries and the grid's cost).
  bool uses_query_summaries() const { return use_summaries_; }

  // Factor blocks in use: the root's K + 1 and one per node derived from.
  std::size_t stored_factors() const { return utility_blocks_used_ + arm_blocks_used_; }
  // Their bytes (the root's included), which stay within the budget but for the root's.
  double stored_factor_bytes() const { return 8.0 * static_cast<double>(utility_blocks_used_ * nu_ + arm_blocks_used_ * nd_); }

 private:
  struct Node {
    int parent = -1;
    int action = -1;
    Observation observation;
    double greedy_value = 0.0;
    int greedy_arm = 0;
    bool known = false;
  };
  // Factor f of a node: 0 the utility weights, 1 + k arm k's weights.
  int factor_of(int action) const { return model_.is_arm(action) ? 1 + action : 0; }
  int& factor_id(int node, int f) { return factor_ids_[static_cast<std::size_t>(node) * (static_cast<std::size_t>(arms_) + 1) + static_cast<std::size_t>(f)]; }
  // Factor f of `node`, computed again if not stored (and then stored, within the budget); `level` counts the
  // recursion, each level's recomputed factor in its own chain buffer.
  const double* resolve(int node, int f, std::size_t level);
  // Stores factor f of `node` whatever the budget (the root's); returns its block id.
  int store(int node, int f);
  double* block(int f, int id) { return (f == 0 ? utility_blocks_ : arm_blocks_)[static_cast<std::size_t>(id)]; }
  int new_block(int f);        // a fresh stored block in f's pool (its contents to be written); its id
  bool fits(int f) const;      // whether one more of f's blocks stays within the budget
  // dst = src * likelihood of (action, o), normalised; returns the evidence (0: impossible).
  double bayes(const double* src, double* dst, int action, const Observation& o) const;
  // The same without the normalisation: dst = src * likelihood; returns its sum.
  double weigh(const double* src, double* dst, int action, const Observation& o) const;
  void ensure(int node);
  // The means factor f's weights `w` give, written into a node's `stats`: E[u] for f = 0, else E[d_{f-1}].
  // Divides `w` by `total` first, in the same pass for the utility factor (1: already normalised).
  void mean_of_factor(int f, double* w, double total, double* stats) const;
  void evaluate(int node);
  // A query outcome from the marginals of the parent's utility factor (computed, or found among the last few).
  double derive_from_summary(int parent, const Observation& o, double* mean_u);

  // The marginals of the last few utility factors, by the node whose factor it is (the nearest ancestor-or-self
  // that is the root or follows a query), the least recently used replaced first.
  struct CachedSummary {
    int owner = -1;
    std::uint64_t used = 0;
    QueryMarginals::Summary summary;
  };

  const HubModel& model_;
  std::size_t nu_, nd_;
  int items_, arms_;
  std::size_t mean_d_offset_ = 0, values_offset_ = 0;
  std::vector<std::vector<HypothesisGrid::ValueIndex>> value_;  // [item][v]: the value index of item's utility in hypothesis v
  std::vector<double> item_likelihood_;            // [item][d] = d(item)
  std::vector<std::vector<std::uint16_t>> beta_level_;  // [teacher][v]: candidate index of its beta (empty: beta known)
  std::vector<Node> nodes_;
  std::vector<int> factor_ids_;  // [node][K + 1]; -1: the node's own changed factor, -2 - X: ancestor X's; not stored
  ChunkedSlots stats_;           // [node]: E[u] (N), E[d_k] (K x N), arm values (K)
  ChunkedSlots utility_blocks_, arm_blocks_;
  std::size_t utility_blocks_used_ = 0, arm_blocks_used_ = 0;
  double factor_budget_bytes_;
  std::vector<std::vector<double>> chain_;  // [level]: a factor computed again, not stored
  std::vector<double> scratch_;  // a factor being derived
  std::vector<int> scratch_block_ids_;
  QueryMarginals marginals_;
  bool use_summaries_ = false;
  std::vector<CachedSummary> summaries_;
  std::uint64_t summary_clock_ = 0;
  std::vector<double> mean_u_;  // a query outcome's E[u] from the marginals
};

}  // namespace hublab
