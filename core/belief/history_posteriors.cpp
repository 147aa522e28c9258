#include "belief/history_posteriors.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "belief/normalisation.h"

namespace hublab {
namespace {

// dst[v] = src[v] * likelihood(v) for v < n, and their sum, as four running
// sums (v mod 4) added pairwise at the end: four chains of adds that overlap,
// where one sum in v order waits on every add before it.
template <typename Likelihood>
double weigh_pass(const double* src, double* dst, std::size_t n, Likelihood likelihood) {
  double s[4] = {};
  std::size_t v = 0;
  for (; v + 4 <= n; v += 4)
    for (std::size_t j = 0; j < 4; ++j) s[j] += (dst[v + j] = src[v + j] * likelihood(v + j));
  for (; v < n; ++v) s[0] += (dst[v] = src[v] * likelihood(v));
  return (s[0] + s[1]) + (s[2] + s[3]);
}

}  // namespace

HistoryPosteriors::HistoryPosteriors(const HubModel& model, double factor_budget_bytes, QuerySummaries summaries)
    : model_(model), nu_(model.grid().num_utility_vectors()), nd_(model.grid().num_distributions()),
      items_(model.grid().num_items()), arms_(model.num_arms()), factor_budget_bytes_(factor_budget_bytes), marginals_(model) {
  use_summaries_ = marginals_.used(summaries);
  mean_u_.resize(static_cast<std::size_t>(items_));
  const auto n = static_cast<std::size_t>(items_), k = static_cast<std::size_t>(arms_);
  mean_d_offset_ = n;
  values_offset_ = n + k * n;
  stats_ = ChunkedSlots(values_offset_ + k);
  utility_blocks_ = ChunkedSlots(nu_);
  arm_blocks_ = ChunkedSlots(nd_);
  scratch_.resize(std::max(nu_, nd_));
  const auto& grid = model.grid();
  value_.resize(n);
  for (int i = 0; i < items_; ++i) {
    auto& values = value_[static_cast<std::size_t>(i)];
    values.reserve(nu_);
    for (std::size_t v = 0; v < nu_; ++v) values.push_back(grid.value_index(i, grid.level_of(v, i)));
  }
  // The distribution table is row-major: each item's column, contiguous.
  item_likelihood_.reserve(n * nd_);
  for (int i = 0; i < items_; ++i)
    for (std::size_t r = 0; r < nd_; ++r) item_likelihood_.push_back(grid.distributions()(static_cast<Eigen::Index>(r), i));
  beta_level_.resize(static_cast<std::size_t>(model.num_teachers()));
  for (int m = 0; m < model.num_teachers(); ++m) {
    if (grid.beta_values(m).size() <= 1) continue;
    auto& bl = beta_level_[static_cast<std::size_t>(m)];
    bl.reserve(nu_);
    for (std::size_t v = 0; v < nu_; ++v) bl.push_back(static_cast<std::uint16_t>(grid.beta_level_of(v, m)));
  }
}

double query_summary_bytes(const Scenario& sc, double outcomes, QuerySummaries summaries) {
  const QueryMarginals plan(sc);
  return plan.used(summaries, outcomes) ? plan.memory_bytes(static_cast<double>(HistoryPosteriors::kCachedSummaries)) : 0.0;
}

double HistoryPosteriors::memory_bytes(const GridCounts& g, double nodes, double parents, double factor_budget_bytes, double depth) {
  const double nu = g.utility_vectors, nd = g.distributions, n = g.items, k = g.arms;
  const auto capacity = [](double x) { return std::exp2(std::ceil(std::log2(std::max(x, 1.0)))); };
  const double stats = ChunkedSlots::memory_bytes((k + 1.0) * n + k, nodes);
  const double node_records = capacity(nodes) * (sizeof(Node) + 4.0 * (k + 1.0));
  // The root's factors, then one factor per parent up to the budget, in either pool (each pool rounds up to whole
  // chunks); past the budget, a factor computed again is held in one buffer per level of the chain it is computed down.
  const double width = std::max(nu, nd);
  const double stored = std::min(parents * width * 8.0, std::max(factor_budget_bytes, 0.0) + width * 8.0);
  const double chains = stored < parents * width * 8.0 ? 8.0 * width * (depth + 1.0) : 0.0;
  const double factors = 8.0 * (nu + k * nd) + stored + chains + ChunkedSlots::memory_bytes(width, 2.0);
  // Per utility hypothesis its value indices and (at most one per teacher) candidate indices; the items' likelihoods.
  const double tables = 2.0 * (n + g.teachers) * nu + 8.0 * n * nd + 8.0 * std::max(nu, nd);
  return stats + node_records + factors + tables;
}

void HistoryPosteriors::ensure(int node) {
  const auto n = static_cast<std::size_t>(node) + 1;
  if (nodes_.size() < n) {
    nodes_.resize(n);
    factor_ids_.resize(n * (static_cast<std::size_t>(arms_) + 1), -1);
    stats_.ensure(n);
  }
}

void HistoryPosteriors::reset(int root, const ProductBelief& belief) {
  for (auto& node : nodes_) node.known = false;
  summaries_.clear();
  ensure(root);
  utility_blocks_used_ = arm_blocks_used_ = 0;
  utility_blocks_.ensure(1);
  arm_blocks_.ensure(static_cast<std::size_t>(arms_));
  double* u = utility_blocks_[utility_blocks_used_];
  factor_id(root, 0) = static_cast<int>(utility_blocks_used_++);
  for (std::size_t v = 0; v < nu_; ++v) u[v] = belief.utility_weights()[static_cast<Eigen::Index>(v)];
  for (int k = 0; k < arms_; ++k) {
    double* d = arm_blocks_[arm_blocks_used_];
    factor_id(root, 1 + k) = static_cast<int>(arm_blocks_used_++);
    for (std::size_t r = 0; r < nd_; ++r) d[r] = belief.arm_weights(k)[static_cast<Eigen::Index>(r)];
  }
  Node& r = nodes_[static_cast<std::size_t>(root)];
  r = Node{};
  r.known = true;
  mean_of_factor(0, u, 1.0, stats_[static_cast<std::size_t>(root)]);
  for (int k = 0; k < arms_; ++k)
    mean_of_factor(1 + k, arm_blocks_[static_cast<std::size_t>(factor_id(root, 1 + k))], 1.0, stats_[static_cast<std::size_t>(root)]);
  evaluate(root);
}

void HistoryPosteriors::compact(const std::vector<int>& new_id) {
  std::size_t root = new_id.size();
  for (std::size_t old = 0; old < new_id.size(); ++old)
    if (new_id[old] == 0) root = old;
  if (root == new_id.size() || !has(static_cast<int>(root))) throw std::logic_error("HistoryPosteriors: the new root has no posterior");
  summaries_.clear();  // keyed by old node ids
  // The new root loses its parent and its ancestors: every factor it does not store yet is stored first (none
  // could be computed again), past the budget if need be; kept nodes that refer to a dropped ancestor's factor
  // refer to the root's copy of it.
  const std::size_t ids = static_cast<std::size_t>(arms_) + 1;
  std::vector<int> root_ids(ids);
  for (std::size_t f = 0; f < ids; ++f) root_ids[f] = store(static_cast<int>(root), static_cast<int>(f));
  std::size_t kept = 0;
  for (std::size_t old = 0; old < new_id.size() && old < nodes_.size(); ++old) {
    if (new_id[old] < 0) continue;
    const auto to = static_cast<std::size_t>(new_id[old]);
    Node n = nodes_[old];
    n.parent = n.parent < 0 || to == 0 ? -1 : new_id[static_cast<std::size_t>(n.parent)];
    if (to == 0) n.action = -1;  // the root: every factor stored
    nodes_[to] = n;
    for (std::size_t f = 0; f < ids; ++f) {
      const int id = to == 0 ? root_ids[f] : factor_ids_[old * ids + f];
      const int owner = id <= -2 ? -2 - id : -1;  // an ancestor's changed factor, not stored
      factor_ids_[to * ids + f] = owner < 0 ? id : new_id[static_cast<std::size_t>(owner)] >= 0 ? -2 - new_id[static_cast<std::size_t>(owner)] : root_ids[f];
    }
    if (to != old) std::copy_n(stats_[old], stats_.width(), stats_[to]);
    kept = std::max(kept, to + 1);
  }
  nodes_.resize(kept);
  factor_ids_.resize(kept * ids);
  // Keep the factor blocks the kept nodes refer to, in the same order (new ids never exceed old ones).
  for (int pool = 0; pool < 2; ++pool) {
    ChunkedSlots& blocks = pool == 0 ? utility_blocks_ : arm_blocks_;
    std::size_t& used = pool == 0 ? utility_blocks_used_ : arm_blocks_used_;
    std::vector<int>& remap = scratch_block_ids_;
    remap.assign(used, -1);
    for (std::size_t node = 0; node < kept; ++node)
      for (std::size_t f = pool == 0 ? 0 : 1; f < (pool == 0 ? 1 : ids); ++f) {
        const int id = factor_ids_[node * ids + f];
        if (id >= 0) remap[static_cast<std::size_t>(id)] = 0;
      }
    std::size_t next = 0;
    for (std::size_t b = 0; b < used; ++b) {
      if (remap[b] < 0) continue;
      if (next != b) std::copy_n(blocks[b], blocks.width(), blocks[next]);
      remap[b] = static_cast<int>(next++);
    }
    used = next;
    for (std::size_t node = 0; node < kept; ++node)
      for (std::size_t f = pool == 0 ? 0 : 1; f < (pool == 0 ? 1 : ids); ++f) {
        int& id = factor_ids_[node * ids + f];
        if (id >= 0) id = remap[static_cast<std::size_t>(id)];
      }
  }
}

double HistoryPosteriors::derive(int node, int parent, int action, const Observation& o) {
  const double p = try_derive(node, parent, action, o);
  if (!(p > 0.0)) throw std::domain_error("HistoryPosteriors: impossible observation");
  return p;
}

double HistoryPosteriors::bayes(const double* src, double* dst, int action, const Observation& o) const {
  const double total = weigh(src, dst, action, o);
  if (!(total > 0.0)) return 0.0;
  const std::size_t n = model_.is_arm(action) ? nd_ : nu_;
  const double inverse = inverse_or_zero(total);
  for (std::size_t i = 0; i < n; ++i) dst[i] = normalised(dst[i], total, inverse);
  return total;
}

double HistoryPosteriors::weigh(const double* src, double* dst, int action, const Observation& o) const {
  if (model_.is_arm(action)) {
    const double* lik = item_likelihood_.data() + static_cast<std::size_t>(o.item) * nd_;
    return weigh_pass(src, dst, nd_, [lik](std::size_t r) { return lik[r]; });
  }
  const auto& q = model_.scenario().query_profile[static_cast<std::size_t>(o.pair)];
  const int winner = o.label == 1 ? q.second : q.first;
  const int loser = o.label == 1 ? q.first : q.second;
  const AnswerTable& answers = model_.answers();
  const double* table = answers.teacher_table(o.teacher);
  const HypothesisGrid::ValueIndex* vw = value_[static_cast<std::size_t>(winner)].data();
  const HypothesisGrid::ValueIndex* vl = value_[static_cast<std::size_t>(loser)].data();
  const std::uint16_t* bl = beta_level_[static_cast<std::size_t>(o.teacher)].data();
  if (beta_level_[static_cast<std::size_t>(o.teacher)].empty())  // a known beta
    return weigh_pass(src, dst, nu_, [&answers, table, vw, vl](std::size_t v) { return table[answers.entry(0, vw[v], vl[v])]; });
  return weigh_pass(src, dst, nu_, [&answers, table, bl, vw, vl](std::size_t v) { return table[answers.entry(bl[v], vw[v], vl[v])]; });
}

// A node's factor f: a stored block (id >= 0), its own changed factor (-1), or an ancestor X's changed factor
// (-2 - X) when X's was not stored. A factor not stored is computed from its owner's parent's, the same
// arithmetic as when it was first derived (so the same bits), and stored if the budget allows, else held in
// the chain buffer of its level.
const double* HistoryPosteriors::resolve(int node, int f, std::size_t level) {
  const int id = factor_id(node, f);
  if (id >= 0) return block(f, id);
  const int owner = id == -1 ? node : -2 - id;
  const int owner_id = factor_id(owner, f);
  if (owner_id >= 0) {
    factor_id(node, f) = owner_id;  // stored since: refer to it directly
    return block(f, owner_id);
  }
  const Node& n = nodes_[static_cast<std::size_t>(owner)];
  const double* src = resolve(n.parent, f, level + 1);
  if (fits(f)) {
    const int id = new_block(f);
    bayes(src, block(f, id), n.action, n.observation);
    factor_id(owner, f) = id;
    factor_id(node, f) = id;
    return block(f, id);
  }
  if (chain_.size() <= level) chain_.resize(level + 1);
  std::vector<double>& buffer = chain_[level];
  buffer.resize(std::max(nu_, nd_));
  bayes(src, buffer.data(), n.action, n.observation);
  return buffer.data();
}

int HistoryPosteriors::store(int node, int f) {
  const double* w = resolve(node, f, 0);
  if (factor_id(node, f) >= 0) return factor_id(node, f);
  // Past the budget: a copy of what was computed, stored for this node alone.
  const int id = new_block(f);
  std::copy_n(w, f == 0 ? nu_ : nd_, block(f, id));
  factor_id(node, f) = id;
  return id;
}

int HistoryPosteriors::new_block(int f) {
  ChunkedSlots& pool = f == 0 ? utility_blocks_ : arm_blocks_;
  std::size_t& used = f == 0 ? utility_blocks_used_ : arm_blocks_used_;
  pool.ensure(used + 1);
  return static_cast<int>(used++);
}

bool HistoryPosteriors::fits(int f) const {
  return stored_factor_bytes() + 8.0 * static_cast<double>(f == 0 ? nu_ : nd_) <= factor_budget_bytes_;
}

double HistoryPosteriors::try_derive(int node, int parent, int action, const Observation& o) {
  if (!has(parent)) throw std::logic_error("HistoryPosteriors: parent posterior missing");
  ensure(node);
  // A parent stores its own changed factor when the budget allows, so that its children refer to a stored block.
  const Node& p = nodes_[static_cast<std::size_t>(parent)];
  if (p.action >= 0 && factor_id(parent, factor_of(p.action)) == -1 && fits(factor_of(p.action))) resolve(parent, factor_of(p.action), 0);
  const int f = factor_of(action);
  const bool summarised = use_summaries_ && o.is_query();
  const double total = summarised ? derive_from_summary(parent, o, mean_u_.data()) : weigh(resolve(parent, f, 0), scratch_.data(), action, o);
  // `node` is being overwritten: the marginals of its old utility factor go (after the derivation above,
  // which may have read them, or just made them, if `node` was its parent's owner).
  for (auto& c : summaries_)
    if (c.owner == node) c = CachedSummary{};
  Node& n = nodes_[static_cast<std::size_t>(node)];
  if (!(total > 0.0)) {
    n.known = false;
    return 0.0;
  }
  n.parent = parent;
  n.action = action;
  n.observation = o;
  n.known = true;
  const std::size_t ids = static_cast<std::size_t>(arms_) + 1;
  for (std::size_t g = 0; g < ids; ++g) {  // the parent's own changed factor, if not stored, is the child's -2 - parent
    const int id = factor_ids_[static_cast<std::size_t>(parent) * ids + g];
    factor_ids_[static_cast<std::size_t>(node) * ids + g] = id == -1 ? -2 - parent : id;
  }
  factor_id(node, f) = -1;
  double* stats = stats_[static_cast<std::size_t>(node)];
  std::copy_n(stats_[static_cast<std::size_t>(parent)], stats_.width(), stats);
  if (summarised)
    std::copy(mean_u_.begin(), mean_u_.end(), stats);
  else
    mean_of_factor(f, scratch_.data(), total, stats);  // normalises scratch_ too, as bayes() would
  evaluate(node);
  return total;
}

double HistoryPosteriors::derive_from_summary(int parent, const Observation& o, double* mean_u) {
  int owner = parent;
  while (nodes_[static_cast<std::size_t>(owner)].action >= 0 && model_.is_arm(nodes_[static_cast<std::size_t>(owner)].action))
    owner = nodes_[static_cast<std::size_t>(owner)].parent;
  CachedSummary* entry = nullptr;
  for (auto& c : summaries_)
    if (c.owner == owner) entry = &c;
  if (entry == nullptr) {
    if (summaries_.size() < kCachedSummaries) {
      entry = &summaries_.emplace_back();
    } else {
      entry = &*std::min_element(summaries_.begin(), summaries_.end(), [](const CachedSummary& a, const CachedSummary& b) { return a.used < b.used; });
    }
    marginals_.compute(resolve(parent, 0, 0), entry->summary);
    entry->owner = owner;
  }
  entry->used = ++summary_clock_;
  return marginals_.child(entry->summary, o.teacher, o.pair, o.label, mean_u);
}

namespace {

// For N items at once, m_i = sum over v of w[v] * col_i[v] in one pass (and,
// if Divide, w[v] normalised by total first): per item two running sums (even
// and odd v) added at the end, 2 N independent chains of adds that overlap
// instead of waiting on one another.
template <int N, bool Divide>
void mean_block(double* w, double total, std::size_t n, const double* const* cols, double* means) {
  double inverse = Divide ? inverse_or_zero(total) : 1.0;
  if (inverse == 0.0) {  // the rare total whose inverse overflows: divide first, then the plain pass
    for (std::size_t v = 0; v < n; ++v) w[v] /= total;
    inverse = 1.0;
  }
  double sums[N][2] = {};  // per item, the even and the odd v
  std::size_t v = 0;
  for (; v + 2 <= n; v += 2) {
    double x0 = w[v], x1 = w[v + 1];
    if (Divide && inverse != 1.0) {
      w[v] = x0 = x0 * inverse;
      w[v + 1] = x1 = x1 * inverse;
    }
    for (int i = 0; i < N; ++i) {
      sums[i][0] += x0 * cols[i][v];
      sums[i][1] += x1 * cols[i][v + 1];
    }
  }
  if (v < n) {
    double x = w[v];
    if (Divide && inverse != 1.0) w[v] = x = x * inverse;
    for (int i = 0; i < N; ++i) sums[i][0] += x * cols[i][v];
  }
  for (int i = 0; i < N; ++i) means[i] = sums[i][0] + sums[i][1];
}

constexpr int kMeanBlock = 6;  // items per pass, two accumulators each: 12 of x86-64's 16 vector registers (and wasm's locals)
using MeanKernel = void (*)(double*, double, std::size_t, const double* const*, double*);
template <bool Divide, std::size_t... I>
constexpr std::array<MeanKernel, kMeanBlock> mean_kernels(std::index_sequence<I...>) {
  return {&mean_block<static_cast<int>(I) + 1, Divide>...};
}
constexpr auto kMeanDividing = mean_kernels<true>(std::make_index_sequence<kMeanBlock>{});
constexpr auto kMeanOnly = mean_kernels<false>(std::make_index_sequence<kMeanBlock>{});

}  // namespace

void HistoryPosteriors::mean_of_factor(int f, double* w, double total, double* stats) const {
  // x / 1 is x exactly: a total of 1 needs no normalisation (the bits are the same).
  if (f == 0) {  // E[u], one pass over w per block of items
    const auto& u = model_.grid().utilities();
    for (int first = 0; first < items_; first += kMeanBlock) {
      const double* cols[kMeanBlock];
      const int block = std::min(kMeanBlock, items_ - first);
      for (int i = 0; i < block; ++i) cols[i] = u.data() + static_cast<std::size_t>(first + i) * nu_;  // column-major: item's column
      const bool divide = first == 0 && total != 1.0;  // the first block divides w for all
      (divide ? kMeanDividing : kMeanOnly)[static_cast<std::size_t>(block - 1)](w, total, nu_, cols, stats + first);
    }
    return;
  }
  // E[d_k] of arm k = f - 1
  if (total != 1.0) {
    const double inverse = inverse_or_zero(total);
    for (std::size_t r = 0; r < nd_; ++r) w[r] = normalised(w[r], total, inverse);
  }
  double* mean = stats + mean_d_offset_ + static_cast<std::size_t>(f - 1) * static_cast<std::size_t>(items_);
  const auto& d = model_.grid().distributions();
  for (int i = 0; i < items_; ++i) mean[i] = 0.0;
  for (std::size_t r = 0; r < nd_; ++r) {
    if (w[r] == 0.0) continue;
    for (int i = 0; i < items_; ++i) mean[i] += w[r] * d(static_cast<Eigen::Index>(r), i);
  }
}

void HistoryPosteriors::evaluate(int node) {
  double* b = stats_[static_cast<std::size_t>(node)];
  const double* mean_u = b;
  int best = 0;
  double best_value = 0.0;
  for (int k = 0; k < arms_; ++k) {
    const double* mean_d = b + mean_d_offset_ + static_cast<std::size_t>(k) * static_cast<std::size_t>(items_);
    double value = 0.0;
    for (int i = 0; i < items_; ++i) value += mean_u[i] * mean_d[i];  // E[u . d_k] = E[u] . E[d_k]: independent factors
    b[values_offset_ + static_cast<std::size_t>(k)] = value;
    if (k == 0 || value > best_value) {
      best = k;
      best_value = value;
    }
  }
  nodes_[static_cast<std::size_t>(node)].greedy_value = best_value;
  nodes_[static_cast<std::size_t>(node)].greedy_arm = best;
}

}  // namespace hublab
