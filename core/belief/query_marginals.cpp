#include "belief/query_marginals.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <unordered_set>

#include "belief/normalisation.h"

namespace hublab {
namespace {

using Mask = std::uint32_t;
constexpr int kMaxAxes = 32;
// Below this many hypotheses a direct pass is a few microseconds: a summary's bookkeeping would not pay, and
// small grids (the paper's 27) keep the direct update's bits.
constexpr std::size_t kMinHypotheses = 4096;

Mask bit(int axis) { return Mask(1) << axis; }

// sum of a[x] b[x], two running sums (even and odd x) so that the adds overlap.
double dot(const double* a, const double* b, std::size_t n) {
  double s0 = 0.0, s1 = 0.0;
  std::size_t x = 0;
  for (; x + 2 <= n; x += 2) {
    s0 += a[x] * b[x];
    s1 += a[x + 1] * b[x + 1];
  }
  if (x < n) s0 += a[x] * b[x];
  return s0 + s1;
}

}  // namespace

QueryMarginals::QueryMarginals(const Scenario& sc) {
  items_ = sc.num_items();
  for (const auto& levels : sc.utility_levels) dims_.push_back(levels.size());
  beta_axis_.assign(sc.teachers.size(), -1);
  for (std::size_t m = 0; m < sc.teachers.size(); ++m)
    if (sc.teachers[m].beta_unknown()) {
      beta_axis_[m] = static_cast<int>(dims_.size());
      dims_.push_back(sc.teachers[m].beta_candidates.size());
    }
  for (auto d : dims_) hypotheses_ *= d;
  const auto& profile = sc.query_profile;
  if (dims_.size() > static_cast<std::size_t>(kMaxAxes) || profile.empty() || sc.teachers.empty()) return;
  full_ = dims_.size() == static_cast<std::size_t>(kMaxAxes) ? ~Mask(0) : bit(static_cast<int>(dims_.size())) - 1;

  // The groups: one per distinct (pair's items, teacher's beta axis if hidden).
  const auto group_mask = [&](std::size_t m, std::size_t p) {
    const int beta = beta_axis_[m];
    return bit(profile[p].first) | bit(profile[p].second) | (beta >= 0 ? bit(beta) : 0);
  };
  std::vector<Mask> masks;
  for (std::size_t m = 0; m < sc.teachers.size(); ++m)
    for (std::size_t p = 0; p < profile.size(); ++p) masks.push_back(group_mask(m, p));
  std::sort(masks.begin(), masks.end());
  masks.erase(std::unique(masks.begin(), masks.end()), masks.end());
  const auto n_items = static_cast<std::size_t>(items_);
  for (Mask mask : masks) {
    Group g;
    g.mask = mask;
    g.first = std::countr_zero(mask);
    g.second = std::countr_zero(mask & (mask - 1));
    g.size = size_of(mask);
    g.offset = summary_doubles_;
    summary_doubles_ += (n_items + 1) * g.size;
    groups_.push_back(g);
  }
  double child_sizes = 0.0;
  for (std::size_t m = 0; m < sc.teachers.size(); ++m)
    for (std::size_t p = 0; p < profile.size(); ++p) {
      const Mask mask = group_mask(m, p);
      const auto it = std::lower_bound(groups_.begin(), groups_.end(), mask, [](const Group& g, Mask x) { return g.mask < x; });
      group_of_.push_back(static_cast<int>(it - groups_.begin()));
      child_sizes += static_cast<double>(n_items + 1) * static_cast<double>(it->size);
    }
  child_work_ = child_sizes / static_cast<double>(group_of_.size());

  // The memo compute() builds, in sizes only: its work and the workspace it needs.
  std::unordered_set<Mask> computed;
  const auto plan = [&](auto&& self, Mask mask) -> void {
    if (mask == full_ || computed.count(mask) > 0) return;
    const Mask super = mask | bit(std::countr_zero(~mask));
    self(self, super);
    summary_work_ += static_cast<double>(size_of(super));
    workspace_ += size_of(mask);
    computed.insert(mask);
  };
  for (const Group& g : groups_) {
    plan(plan, g.mask);
    for (int i = 0; i < items_; ++i)
      if (i != g.first && i != g.second) {
        plan(plan, g.mask | bit(i));
        summary_work_ += static_cast<double>(size_of(g.mask | bit(i)));  // V_{A,i}'s reduction
      }
  }
  memo_.reserve(computed.size());
}

QueryMarginals::QueryMarginals(const HubModel& model) : QueryMarginals(model.scenario()) {
  model_ = &model;
  if (hypotheses_ != model.grid().num_utility_vectors()) throw std::logic_error("QueryMarginals: the hypotheses are not the full grid of their axes");
  std::vector<Observation> outcomes;
  model.observations(model.num_arms(), outcomes);
  model_outcomes_ = static_cast<double>(outcomes.size());
}

// The tables child() and compute() read, made at the first compute(): a HistoryPosteriors that never uses
// summaries never pays for them.
void QueryMarginals::tabulate() {
  const HubModel& model = *model_;
  const HypothesisGrid& grid = model.grid();
  for (const Group& g : groups_) {  // the pair's level values over the group's tensor
    pair_levels_at_.push_back(pair_levels_.size());
    for (int item : {g.first, g.second}) {
      const std::size_t stride = stride_in(g.mask, item), dim = dims_[static_cast<std::size_t>(item)];
      for (std::size_t x = 0; x < g.size; ++x) pair_levels_.push_back(grid.levels(item)[x / stride % dim]);
    }
  }
  // Each (teacher, pair, label)'s likelihood over its group's tensor.
  const AnswerTable& answers = model.answers();
  const auto& profile = model.scenario().query_profile;
  for (int m = 0; m < model.num_teachers(); ++m)
    for (std::size_t p = 0; p < profile.size(); ++p) {
      const Group& g = groups_[static_cast<std::size_t>(group_of_[static_cast<std::size_t>(m) * profile.size() + p])];
      const int beta = beta_axis_[static_cast<std::size_t>(m)];
      const std::size_t sb = beta >= 0 ? stride_in(g.mask, beta) : 1, db = beta >= 0 ? dims_[static_cast<std::size_t>(beta)] : 1;
      const double* table = answers.teacher_table(m);
      for (int label = 0; label < 2; ++label) {
        const int winner = label == 1 ? profile[p].second : profile[p].first, loser = label == 1 ? profile[p].first : profile[p].second;
        const std::size_t sw = stride_in(g.mask, winner), sl = stride_in(g.mask, loser);
        const std::size_t dw = dims_[static_cast<std::size_t>(winner)], dl = dims_[static_cast<std::size_t>(loser)];
        likelihood_at_.push_back(likelihoods_.size());
        for (std::size_t x = 0; x < g.size; ++x)
          likelihoods_.push_back(table[answers.entry(x / sb % db, grid.value_index(winner, static_cast<int>(x / sw % dw)),
                                                     grid.value_index(loser, static_cast<int>(x / sl % dl)))]);
      }
    }
}

double QueryMarginals::memory_bytes(double summaries) const {
  double groups = 0.0;
  for (const Group& g : groups_) groups += static_cast<double>(g.size);
  const double tables = 2.0 * static_cast<double>(group_of_.size()) * child_work_ / (items_ + 1.0) + 2.0 * groups;  // likelihoods, pair levels
  return 8.0 * (summaries * static_cast<double>(summary_doubles_) + static_cast<double>(workspace_) + tables);
}

bool QueryMarginals::pays(double outcomes) const {
  // The direct update: per outcome a weighing pass and a means pass over |U| (N + 2 per hypothesis).
  const double direct = outcomes * static_cast<double>(hypotheses_) * (items_ + 2.0);
  return available() && hypotheses_ >= kMinHypotheses && 2.0 * (summary_work_ + outcomes * child_work_) <= direct;
}

std::size_t QueryMarginals::size_of(Mask mask) const {
  std::size_t size = 1;
  for (Mask rest = mask; rest != 0; rest &= rest - 1) size *= dims_[static_cast<std::size_t>(std::countr_zero(rest))];
  return size;
}

std::size_t QueryMarginals::stride_in(Mask mask, int axis) const { return size_of(mask & (bit(axis) - 1)); }

// W_mask = W_super summed over axis j, j the lowest axis outside `mask`, so that starting from w the highest
// axes go first: summing out a high axis adds whole contiguous slabs. Every axis below j is in `mask`, so in
// super's layout (increasing axes, first fastest) j's slabs are `inner` = prod dims[0..j) apart.
const double* QueryMarginals::marginal(Mask mask, const double* w) {
  if (mask == full_) return w;
  if (const auto it = memo_.find(mask); it != memo_.end()) return work_.data() + it->second;
  const int j = std::countr_zero(~mask);
  const double* src = marginal(mask | bit(j), w);
  const std::size_t offset = memo_end_;
  memo_end_ += size_of(mask);
  double* out = work_.data() + offset;
  const std::size_t inner = stride_in(mask | bit(j), j), dj = dims_[static_cast<std::size_t>(j)];
  const std::size_t outer = size_of(mask) / inner;
  for (std::size_t o = 0; o < outer; ++o) {
    const double* slab = src + o * dj * inner;
    double* dst = out + o * inner;
    std::copy_n(slab, inner, dst);
    for (std::size_t l = 1; l < dj; ++l)
      for (std::size_t r = 0; r < inner; ++r) dst[r] += slab[l * inner + r];
  }
  memo_.emplace(mask, offset);
  return out;
}

void QueryMarginals::compute(const double* w, Summary& out) {
  memo_.clear();
  memo_end_ = 0;
  if (work_.size() < workspace_) work_.resize(workspace_);
  out.values.resize(summary_doubles_);
  if (model_ == nullptr) throw std::logic_error("QueryMarginals: a plan alone computes nothing");
  if (likelihood_at_.empty()) tabulate();
  const HypothesisGrid& grid = model_->grid();
  for (std::size_t gi = 0; gi < groups_.size(); ++gi) {
    const Group& g = groups_[gi];
    double* wa = out.values.data() + g.offset;
    std::copy_n(marginal(g.mask, w), g.size, wa);
    for (int i = 0; i < items_; ++i) {
      double* v = wa + (static_cast<std::size_t>(i) + 1) * g.size;
      if (i == g.first || i == g.second) {  // the item's level is one of the group's axes
        const double* level = pair_levels_.data() + pair_levels_at_[gi] + (i == g.first ? 0 : g.size);
        for (std::size_t x = 0; x < g.size; ++x) v[x] = wa[x] * level[x];
        continue;
      }
      // V_{A,i}: W_{A+i} reduced over i's axis, each level weighted by its value.
      const Mask mask = g.mask | bit(i);
      const double* t = marginal(mask, w);
      const std::size_t inner = stride_in(mask, i), di = dims_[static_cast<std::size_t>(i)], outer = g.size / inner;
      const auto& levels = grid.levels(i);
      for (std::size_t o = 0; o < outer; ++o) {
        double* dst = v + o * inner;
        const double* slab = t + o * di * inner;
        for (std::size_t r = 0; r < inner; ++r) dst[r] = slab[r] * levels[0];
        for (std::size_t l = 1; l < di; ++l)
          for (std::size_t r = 0; r < inner; ++r) dst[r] += slab[l * inner + r] * levels[l];
      }
    }
  }
}

double QueryMarginals::child(const Summary& s, int teacher, int pair, int label, double* mean_u) const {
  const std::size_t key = static_cast<std::size_t>(teacher) * model_->scenario().query_profile.size() + static_cast<std::size_t>(pair);
  const Group& g = groups_[static_cast<std::size_t>(group_of_[key])];
  const double* lik = likelihoods_.data() + likelihood_at_[2 * key + static_cast<std::size_t>(label)];
  const double* wa = s.values.data() + g.offset;
  const double total = dot(wa, lik, g.size);
  if (!(total > 0.0)) return 0.0;
  // As the direct update normalises: times 1 / total, unless that overflows.
  const double inverse = inverse_or_zero(total);
  for (int i = 0; i < items_; ++i) {
    const double sum = dot(wa + (static_cast<std::size_t>(i) + 1) * g.size, lik, g.size);
    mean_u[i] = normalised(sum, total, inverse);
  }
  return total;
}

}  // namespace hublab
