#include "policy/naive.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "scenario/scenario_error.h"

namespace hublab {

NaiveData::NaiveData(int num_arms, int num_items)
    : item_counts(static_cast<std::size_t>(num_arms), std::vector<int>(static_cast<std::size_t>(num_items), 0)),
      wins(static_cast<std::size_t>(num_items), std::vector<int>(static_cast<std::size_t>(num_items), 0)) {}

void NaiveData::add(const HubModel& model, int action, const Observation& obs, int teacher) {
  if (model.is_arm(action)) {
    ++item_counts[static_cast<std::size_t>(action)][static_cast<std::size_t>(obs.item)];
  } else if (obs.teacher == teacher) {
    const auto& q = model.scenario().query_profile[static_cast<std::size_t>(obs.pair)];
    const int winner = obs.label == 1 ? q.second : q.first;
    const int loser = obs.label == 1 ? q.first : q.second;
    ++wins[static_cast<std::size_t>(winner)][static_cast<std::size_t>(loser)];
  }
}

Estimates naive_estimate(const NaiveData& data, const HubModel& model, double beta, const NaiveOptions& options) {
  const auto& grid = model.grid();
  const int n = grid.num_items();
  const int k_arms = grid.num_arms();
  const auto sz = [](int i) { return static_cast<std::size_t>(i); };

  // Delta_ij = logit(P^(i > j)) / beta.
  std::vector<std::vector<double>> delta(sz(n), std::vector<double>(sz(n), 0.0));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (i == j) continue;
      const int w_ij = data.wins[sz(i)][sz(j)];
      const int w_ji = data.wins[sz(j)][sz(i)];
      const int answers = w_ij + w_ji;
      double p = answers == 0 ? 0.5 : static_cast<double>(w_ij) / answers;
      if (options.estimator == NaiveEstimator::Original) {
        // The original counted label-1 answers of the sorted pair (lo, hi),
        // "hi preferred", and mapped a count of exactly one to 1 - eps.
        const int lo = std::min(i, j), hi = std::max(i, j);
        if (data.wins[sz(hi)][sz(lo)] == 1) p = (i == hi) ? 1.0 - options.eps : options.eps;
      }
      p = std::clamp(p, options.eps, 1.0 - options.eps);
      delta[sz(i)][sz(j)] = std::log(p / (1.0 - p)) / beta;
    }
  int x = 0, y = 1;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j && delta[sz(i)][sz(j)] > delta[sz(x)][sz(y)]) {
        x = i;
        y = j;
      }
  double u_min = std::numeric_limits<double>::infinity(), u_max = -u_min;
  for (int i = 0; i < n; ++i) {
    u_min = std::min(u_min, grid.levels(i).front());
    u_max = std::max(u_max, grid.levels(i).back());
  }
  Estimates e{Eigen::VectorXd(n), Eigen::VectorXd(k_arms)};
  for (int i = 0; i < n; ++i) {
    const double d_iy = i == y ? 0.0 : delta[sz(i)][sz(y)];
    if (options.estimator == NaiveEstimator::Paper) {
      const double scale = u_max > u_min ? u_max / (u_max - u_min) : 1.0;
      e.utility[i] = scale * d_iy + u_min;
    } else {
      const double d_max = delta[sz(x)][sz(y)];
      e.utility[i] = u_min + (d_max > 0.0 ? (u_max - u_min) * d_iy / d_max : 0.0);
    }
  }
  for (int c = 0; c < k_arms; ++c) {
    const auto& counts = data.item_counts[sz(c)];
    double pulls = 0.0;
    for (int v : counts) pulls += v;
    double value = 0.0;
    for (int i = 0; i < n; ++i) value += (pulls > 0 ? counts[sz(i)] / pulls : 1.0 / n) * e.utility[i];
    e.arm_values[c] = value;
  }
  return e;
}

NaivePolicy::NaivePolicy(const PolicyContext& ctx, const NaiveOptions& options)
    : model_(ctx.model), options_(options), rng_(ctx.seed),
      data_(ctx.model.num_arms(), ctx.model.grid().num_items()), run_(ctx.run), truth_(ctx.truth) {
  if (options.teacher < 0 || options.teacher >= ctx.model.num_teachers())
    throw std::invalid_argument("naive: teacher index out of range");
  if (!(prior_mean_beta(ctx.model.scenario(), options.teacher) > 0.0))
    throw std::invalid_argument("naive: the chosen teacher has beta 0, and Algorithm 1 divides by beta");
  if (options.pool && truth_ == nullptr) throw std::invalid_argument("naive: pool=1 needs the true state");
  if (ctx.model.selection() != Selection::Specific) throw std::invalid_argument("naive: needs specific teacher selection");
}

int NaivePolicy::act(const ProductBelief&) {
  last_act_step_ = steps_taken_ + 1;
  if (steps_taken_ < options_.exploration_steps) {
    const bool pull = rng_.below(2) == 0;
    if (pull) return static_cast<int>(rng_.below(static_cast<std::uint64_t>(model_.num_arms())));
    return model_.profile_query_action(options_.teacher, rng_);
  }
  if (!estimated_) estimate();
  return exploit_arm_;
}

void NaivePolicy::observe(int action, const Observation& obs) {
  if (steps_taken_ < options_.exploration_steps) data_.add(model_, action, obs, options_.teacher);
  ++steps_taken_;
}

void NaivePolicy::estimate() {
  if (options_.pool) {
    // The earlier runs' exploration, drawn afresh from the same world.
    const long extra = static_cast<long>(run_) * options_.exploration_steps;
    for (long s = 0; s < extra; ++s) {
      const bool pull = rng_.below(2) == 0;
      const int action = pull ? static_cast<int>(rng_.below(static_cast<std::uint64_t>(model_.num_arms())))
                              : model_.profile_query_action(options_.teacher, rng_);
      const Observation obs = model_.sample_observation(*truth_, action, rng_);
      data_.add(model_, action, obs, options_.teacher);
    }
  }
  const double beta = prior_mean_beta(model_.scenario(), options_.teacher);
  estimates_ = naive_estimate(data_, model_, beta, options_);
  exploit_arm_ = 0;
  for (int c = 1; c < model_.num_arms(); ++c)
    if (estimates_.arm_values[c] > estimates_.arm_values[exploit_arm_]) exploit_arm_ = c;
  estimated_ = true;
}

Estimates NaivePolicy::estimates(const ProductBelief&) const {
  if (estimated_) return estimates_;
  const double beta = prior_mean_beta(model_.scenario(), options_.teacher);
  return naive_estimate(data_, model_, beta, options_);
}

PolicyInsight NaivePolicy::inspect() const {
  PolicyInsight in;
  in.kind = "phase";
  const auto& sc = model_.scenario();
  // The phase of the last decision (before the first one: of the next).
  const int step = std::max(last_act_step_, 1);
  if (step <= options_.exploration_steps) {
    in.summary = "exploring at random: step " + std::to_string(step) + " of " + std::to_string(options_.exploration_steps) +
                 ", asking " + sc.teachers[static_cast<std::size_t>(options_.teacher)].name + " or pulling an arm";
    return in;
  }
  // T = 0 and no decision yet: the first one estimates (from no data), so there is no arm to name.
  if (!estimated_) {
    in.summary = "about to estimate from the " + std::to_string(options_.exploration_steps) + " exploration steps and exploit the best arm";
    return in;
  }
  in.summary = "exploiting " + sc.arms[static_cast<std::size_t>(exploit_arm_)] + ", the best arm of Algorithm 1's estimates";
  for (int k = 0; k < model_.num_arms(); ++k) in.actions.push_back({k, estimates_.arm_values[k], -1});
  return in;
}

namespace {

// The teacher of median rationality (the lower median): the paper's choice of
// "the intermediate of 3 teachers". A teacher of unknown beta counts at its
// prior mean, as Algorithm 1 then uses (the agent never reads the truth).
int median_beta_teacher(const Scenario& sc) {
  std::vector<int> order(static_cast<std::size_t>(sc.num_teachers()));
  std::vector<double> mean(order.size());
  for (int m = 0; m < sc.num_teachers(); ++m) {
    order[static_cast<std::size_t>(m)] = m;
    mean[static_cast<std::size_t>(m)] = prior_mean_beta(sc, m);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return mean[static_cast<std::size_t>(a)] < mean[static_cast<std::size_t>(b)]; });
  return order[(order.size() - 1) / 2];
}

}  // namespace

PolicyEntry naive_policy_entry() {
  return {"naive", "Algorithm 1: explore at random for T steps, estimate once, then pull the estimated best arm",
          [](PolicyOptions& opts, const Scenario& sc) {
            NaiveOptions o;
            o.exploration_steps = opts.get_int("T", 50, 0, 100'000'000, "exploration steps");
            o.teacher = opts.get_teacher("teacher", sc, median_beta_teacher(sc),
                                         "the teacher asked, by name or 1-based index (default: the one of median beta)");
            if (!(prior_mean_beta(sc, o.teacher) > 0.0))
              throw ScenarioError(opts.field("teacher"), "teacher \"" + sc.teachers[static_cast<std::size_t>(o.teacher)].name +
                                                             "\" has beta 0: Algorithm 1 divides by beta");
            o.estimator = opts.get_choice("estimator", "paper", {"paper", "original"},
                                          "paper: Algorithm 1 as printed; original: the original code's rescaling") == "paper"
                              ? NaiveEstimator::Paper
                              : NaiveEstimator::Original;
            o.eps = opts.get_double("eps", 1e-6, 1e-300, 0.49, "clamp of P^ away from 0 and 1");
            o.pool = opts.get_bool("pool", false, "emulate the original code's pooling of exploration data across runs (reads the truth)");
            return PolicyRecipe{[o](const PolicyContext& ctx) { return std::make_unique<NaivePolicy>(ctx, o); },
                                Selection::Specific, o.pool};
          }};
}

}  // namespace hublab
