// Every query outcome's posterior means from a few small sums of the parent's
// utility weights, instead of one pass over all |U| hypotheses per outcome.
//
// A query's likelihood depends on a utility hypothesis v only through the
// levels of the pair's two items a, b (and, for a teacher whose beta is
// unknown, the candidate v names: its "beta axis"). The utility hypotheses
// are a full mixed-radix grid (scenario/grid.h: item levels first, then the
// unknown teachers' candidates), so the weights w are a tensor with one axis
// per item and per unknown beta. With A the likelihood's axes, W_S the sum of
// w over every axis outside S, and x a point of A's levels:
//   P(label)  = sum over x of W_A[x] lik(x),
//   E[u_i]    = sum over x of V_{A,i}[x] lik(x) / P(label),
//   V_{A,i}[x] = sum over l of W_{A+i}[x, l] level_i(l)   (for i in the pair: W_A[x] level_i(x)).
// W and V depend on the parent's weights alone, not on the teacher's answer:
// they are computed once per parent factor (each W by summing one axis out
// of a larger one, starting from w: a few passes over |U|), and then every
// answer of every teacher to every pair costs N + 1 dot products over A's
// levels (600 products on 5 items of 10 levels, where the direct update
// visits |U| (N + 1) = 600,000 weights).
//
// The results are the same posteriors summed in another order: equal up to
// rounding, not bit for bit. HistoryPosteriors uses them only where a grid's
// cost says they pay (pays()), so small grids (the paper's) keep the direct
// update's bits.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "model/hub_model.h"

namespace hublab {

// Whether HistoryPosteriors derives query outcomes from QueryMarginals: where
// their cost says so (Auto, the default: pays()), never (the direct pass, for
// comparisons), or wherever the grid allows (for tests on small grids).
enum class QuerySummaries { Auto, Never, Always };

class QueryMarginals {
 public:
  // The sums one parent factor needs, filled by compute(): per likelihood
  // group (below) W_A and, for every item i, V_{A,i}[x] = sum over l_i of
  // W_{A+i}[x, l_i] level_i(l_i) (for i in the pair, W_A[x] level_i(x)).
  struct Summary {
    std::vector<double> values;
  };

  // Plans the sums of `model`'s query outcomes (its query profile, every
  // teacher) and tabulates their likelihoods. Keeps a reference to `model`,
  // which must outlive this.
  explicit QueryMarginals(const HubModel& model);
  // The plan alone, from a valid scenario (no grid is built): its work and
  // size, for the cost model (policy/step_work.h). compute() and child()
  // need the other constructor.
  explicit QueryMarginals(const Scenario& scenario);

  // Whether a summary is cheaper than the direct update of a query action's
  // `outcomes`, with a margin for its bookkeeping: false for grids below a few
  // thousand hypotheses, and when the axes exceed 32.
  bool pays(double outcomes) const;
  // pays() for the model's query actions (false for a plan alone).
  bool worth_it() const { return pays(model_outcomes_); }
  // Whether summaries are used under `mode` for query actions of `outcomes` outcomes (by default the model's).
  bool used(QuerySummaries mode, double outcomes) const {
    return mode == QuerySummaries::Always ? available() : mode == QuerySummaries::Auto && pays(outcomes);
  }
  bool used(QuerySummaries mode) const { return used(mode, model_outcomes_); }
  // Whether the grid allows summaries at all (at most 32 axes, some query).
  bool available() const { return !groups_.empty(); }
  // The work of compute() and of one child(), in additions and products.
  double summary_work() const { return summary_work_; }
  double child_work() const { return child_work_; }
  // The doubles a Summary holds.
  std::size_t summary_doubles() const { return summary_doubles_; }
  // The bytes this takes with `summaries` Summaries kept, its workspace and tables included.
  double memory_bytes(double summaries) const;

  // Fills `out` from utility weights `w` (|U| doubles, normalised).
  void compute(const double* w, Summary& out);
  // For the outcome (teacher, pair, label) of a query: writes E[u_i] of the
  // child's posterior into mean_u[0..N) and returns P(label | pair, teacher)
  // (0: impossible; mean_u is then left as it was). N + 1 dot products of
  // the group's size.
  double child(const Summary& s, int teacher, int pair, int label, double* mean_u) const;

 private:
  using Mask = std::uint32_t;
  // The axes one likelihood depends on: a pair's items and, for a teacher
  // whose beta is hidden, its beta axis. Teachers of known beta share a group.
  struct Group {
    Mask mask = 0;
    int first = 0, second = 0;  // the pair's items
    std::size_t size = 0;       // entries of its tensor
    std::size_t offset = 0;     // into Summary::values: W_A, then V_{A,i} for each item i
  };
  // The tensor of axes `mask` (increasing axis order, first fastest): its size, and one axis's stride in it.
  std::size_t size_of(Mask mask) const;
  std::size_t stride_in(Mask mask, int axis) const;
  void tabulate();  // the likelihoods and the pairs' levels, for compute() and child()
  // The marginal over `mask`, into the workspace (memoised for one compute()); returns where it is.
  const double* marginal(Mask mask, const double* w);

  const HubModel* model_ = nullptr;  // null: a plan alone
  int items_ = 0;
  std::size_t hypotheses_ = 1;
  std::vector<std::size_t> dims_;   // [axis]: items' levels, then unknown teachers' candidates
  std::vector<int> beta_axis_;      // [teacher]: its axis, -1 when its beta is known
  Mask full_ = 0;
  std::vector<Group> groups_;
  std::vector<int> group_of_;               // [teacher * P + pair]: its group
  std::vector<double> likelihoods_;         // per (teacher, pair, label): the answer's likelihood over its group
  std::vector<std::size_t> likelihood_at_;  // [(teacher * P + pair) * 2 + label]: where in likelihoods_
  std::vector<double> pair_levels_;         // per group: level_first(x), then level_second(x), over its tensor
  std::vector<std::size_t> pair_levels_at_; // [group]
  std::size_t summary_doubles_ = 0;
  double summary_work_ = 0.0, child_work_ = 0.0;
  double model_outcomes_ = 0.0;  // the outcomes of one of the model's query actions (0 for a plan alone)
  // compute()'s memo: the marginals computed so far (by mask) and where they are in work_.
  std::unordered_map<Mask, std::size_t> memo_;
  std::size_t memo_end_ = 0;
  std::vector<double> work_;     // allocated at the first compute(): workspace_ doubles
  std::size_t workspace_ = 0;
};

}  // namespace hublab
