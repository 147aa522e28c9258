#include "policy/repeated_queries.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <unordered_map>

namespace hublab {
namespace {

// u_h . d_k for every utility hypothesis h (rows) and arm k (columns), d_k arm k's posterior mean distribution.
Eigen::MatrixXd arm_values_by_hypothesis(const ProductBelief& belief) {
  const int arms = belief.model().num_arms();
  Eigen::MatrixXd d(belief.model().grid().num_items(), arms);
  for (int k = 0; k < arms; ++k) d.col(k) = belief.mean_distribution(k);
  return belief.model().grid().utilities() * d;
}

// C(m + t, t): the multisets of size <= m over t types.
double multisets_up_to(int m, std::size_t t) {
  double c = 1.0;
  for (std::size_t i = 1; i <= t; ++i) c = c * (m + static_cast<double>(i)) / static_cast<double>(i);
  return c;
}

// "Ask m times (cost c each), then exploit a per-step value of `after` for the rest of the H steps":
// the value of a fixed plan, and of a stall when `after` is what exploiting is worth now.
double fixed_plan_value(double cost, double gamma, int m, int steps_left, double after) {
  return -cost * discounted_steps(gamma, m) + std::pow(gamma, m) * after * discounted_steps(gamma, steps_left - m);
}

}  // namespace

// Each sampled sequence derives one outcome per parent: a summary of query outcomes would never pay.
RepeatedQueries::RepeatedQueries(const HubModel& model)
    : model_(model), posteriors_(model, std::numeric_limits<double>::infinity(), QuerySummaries::Never) {
  const auto& grid = model.grid();
  plain_key_.assign(grid.num_utility_vectors(), 0);
  std::size_t stride = 1;
  for (int i = 0; i < grid.num_items(); ++i) {
    for (std::size_t h = 0; h < plain_key_.size(); ++h) plain_key_[h] += static_cast<std::size_t>(grid.level_of(h, i)) * stride;
    stride *= grid.levels(i).size();
  }
  plain_vectors_ = stride;
}

double RepeatedQueries::memory_bytes(const GridCounts& grid, int max_repeats) {
  const double groups = grid.utility_vectors;  // at most one per hypothesis
  return HistoryPosteriors::memory_bytes(grid, max_repeats + 1.0, max_repeats) + 8.0 * grid.utility_vectors * (grid.arms + 2.0) +
         8.0 * groups * (grid.arms + 2.0 * grid.pairs + max_repeats + 2.0) + 4.0 * groups * grid.max_beta_candidates;
}

StepWork RepeatedQueries::step_work(const Scenario& sc, int max_repeats, int samples) {
  const GridCounts g = grid_counts(sc);
  const std::vector<int> counts = doubling_counts(max_repeats);
  StepWork w;
  if (counts.empty()) return w;
  // `samples` sequences of `deepest` outcomes, `actions` times: per sequence a state drawn (|H| + K D) and the
  // posteriors reset to the belief (its means: an answer posterior's visits), then per outcome a posterior
  // whose parent first stores its own changed factor (a second weighing and normalising pass over it).
  const auto add_sampled = [&](double actions, int deepest, double posterior_visits, double factor) {
    w.posterior_visits += actions * samples *
                          (g.utility_vectors + g.arms * g.distributions + answer_posterior_visits(g) + deepest * (posterior_visits + 3.0 * factor));
    w.posteriors += actions * samples * (deepest + 1.0);
  };
  add_sampled(g.arms, counts.back(), pull_posterior_visits(g), g.distributions);  // pulls are always sampled
  // A query's outcome types: both orders of each pair the profile can ask (outcome_types), or of the pair chosen.
  std::set<std::pair<int, int>> pairs;
  for (const auto& q : sc.query_profile) pairs.insert(std::minmax(q.first, q.second));
  const bool chosen = sc.query_choice == QueryChoice::Agent;
  const std::size_t types = chosen ? 2 : 2 * pairs.size();
  const double actions_per_teacher = chosen ? g.pairs : 1.0;
  const double plain = g.utility_vectors / g.beta_profiles;
  for (const auto& teacher : sc.teachers) {
    const double groups = plain * std::max<double>(1.0, static_cast<double>(teacher.beta_candidates.size()));
    int deepest_exact = 0, deepest_sampled = 0;
    double at_counts = 0.0;  // multisets of exactly each exact count
    for (const int c : counts) {
      if (multisets_up_to(c, types) * groups <= kExactWork) {
        deepest_exact = c;
        at_counts += multisets_up_to(c, types) - multisets_up_to(c - 1, types);
      } else {
        deepest_sampled = c;
      }
    }
    if (deepest_exact > 0)  // the groups' arm values, a product over the groups per multiset, G K per multiset counted
      w.posterior_visits += actions_per_teacher * (g.utility_vectors * g.arms * (g.items + 1.0) +
                                                   multisets_up_to(deepest_exact - 1, types) * groups + at_counts * groups * g.arms);
    if (deepest_sampled > 0) add_sampled(actions_per_teacher, deepest_sampled, answer_posterior_visits(g), g.utility_vectors);
  }
  return w;
}

std::vector<int> doubling_counts(int max_repeats) {
  std::vector<int> out;
  for (int m = 2; m <= max_repeats; m *= 2) out.push_back(m);
  return out;
}

std::vector<RepeatedQueries::OutcomeType> RepeatedQueries::outcome_types(int action) const {
  const auto& profile = model_.scenario().query_profile;
  if (model_.chooses_pairs()) {
    const auto& q = profile[static_cast<std::size_t>(model_.pair_of(action))];
    return {{q.first, q.second, 1.0}, {q.second, q.first, 1.0}};
  }
  // (i, j) and (j, i) ask the same question: one pair, both weights.
  std::map<std::pair<int, int>, double> pairs;
  for (std::size_t q = 0; q < profile.size(); ++q)
    pairs[std::minmax(profile[q].first, profile[q].second)] += model_.query_pair_probability(static_cast<int>(q));
  std::vector<OutcomeType> types;
  for (const auto& [pair, p] : pairs) {
    types.push_back({pair.first, pair.second, p});
    types.push_back({pair.second, pair.first, p});
  }
  return types;
}

bool RepeatedQueries::exact(int action, int m) const {
  const int teacher = model_.teacher_of(action);
  if (teacher < 0) return false;  // a pull, or a teacher drawn at random
  const double groups = static_cast<double>(plain_vectors_) * static_cast<double>(model_.grid().beta_values(teacher).size());
  return multisets_up_to(m, outcome_types(action).size()) * groups <= kExactWork;
}

std::vector<double> RepeatedQueries::expected_best_after(const ProductBelief& belief, int action, const std::vector<int>& counts, int samples,
                                                         Rng& rng) const {
  for (std::size_t j = 0; j < counts.size(); ++j)
    if (counts[j] < 1 || (j > 0 && counts[j] < counts[j - 1])) throw std::invalid_argument("RepeatedQueries: counts must be >= 1 and ascending");
  std::vector<int> exact_counts, sampled_counts;
  for (const int m : counts) (exact(action, m) ? exact_counts : sampled_counts).push_back(m);
  const std::vector<double> e = exact_best_after(belief, action, exact_counts);
  const std::vector<double> s = sampled_best_after(belief, action, sampled_counts, samples, rng);
  std::vector<double> out;
  std::size_t ie = 0, is = 0;
  for (const int m : counts) out.push_back(exact(action, m) ? e[ie++] : s[is++]);
  return out;
}

void RepeatedQueries::group(const ProductBelief& belief, int teacher, const std::vector<OutcomeType>& types) const {
  group(belief, std::vector<int>{teacher}, types, std::vector<int>(types.size(), 0));
}

void RepeatedQueries::group(const ProductBelief& belief, const std::vector<int>& teachers, const std::vector<OutcomeType>& types,
                            const std::vector<int>& asked_of) const {
  const auto& grid = model_.grid();
  const AnswerTable& answers = model_.answers();
  const Eigen::VectorXd& w = belief.utility_weights();
  const Eigen::MatrixXd values = arm_values_by_hypothesis(belief);
  std::size_t candidates = 1;  // the teachers' beta levels in mixed radix
  for (const int m : teachers) candidates *= grid.beta_values(m).size();
  group_of_key_.assign(plain_vectors_ * candidates, -1);
  std::vector<std::size_t> first;  // a hypothesis of each group, for its answer probabilities
  std::vector<double> sums;        // [group][arm]
  std::vector<double> mass;        // [group]
  for (Eigen::Index h = 0; h < w.size(); ++h) {
    if (w[h] == 0.0) continue;
    const auto v = static_cast<std::size_t>(h);
    std::size_t key = plain_key_[v];
    for (const int m : teachers) key = key * grid.beta_values(m).size() + static_cast<std::size_t>(grid.beta_level_of(v, m));
    if (group_of_key_[key] < 0) {
      group_of_key_[key] = static_cast<int>(first.size());
      first.push_back(v);
      sums.resize(sums.size() + static_cast<std::size_t>(values.cols()), 0.0);
      mass.push_back(0.0);
    }
    mass[static_cast<std::size_t>(group_of_key_[key])] += w[h];
    double* row = sums.data() + static_cast<std::size_t>(group_of_key_[key]) * static_cast<std::size_t>(values.cols());
    for (Eigen::Index k = 0; k < values.cols(); ++k) row[k] += w[h] * values(h, k);
  }
  const auto groups = static_cast<Eigen::Index>(first.size());
  group_values_ = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(sums.data(), groups, values.cols());
  group_mass_ = Eigen::Map<const Eigen::VectorXd>(mass.data(), groups);
  group_probability_.resize(groups, static_cast<Eigen::Index>(types.size()));
  for (Eigen::Index g = 0; g < groups; ++g)
    for (std::size_t t = 0; t < types.size(); ++t)
      group_probability_(g, static_cast<Eigen::Index>(t)) =
          answers.probability(first[static_cast<std::size_t>(g)], teachers[static_cast<std::size_t>(asked_of[t])], types[t].winner, types[t].loser, 0);
}

std::vector<double> RepeatedQueries::exact_best_after(const ProductBelief& belief, int action, const std::vector<int>& counts) const {
  std::vector<double> out(counts.size(), 0.0);
  if (counts.empty()) return out;
  const std::vector<OutcomeType> types = outcome_types(action);
  group(belief, model_.teacher_of(action), types);
  const int deepest = counts.back();
  // Depth-first over multisets in non-decreasing type order, so that each is
  // visited once: level n holds prod_t P_g(t)^(n_t) per group, and the
  // coefficient multinomial(n; n_t) prod_t c_t^(n_t).
  std::vector<Eigen::VectorXd> weight(static_cast<std::size_t>(deepest) + 1);
  weight[0] = Eigen::VectorXd::Ones(group_values_.rows());
  std::vector<int> of_type(types.size(), 0);
  const auto visit = [&](const auto& self, int n, std::size_t from, double coefficient) -> void {
    for (std::size_t j = 0; j < counts.size(); ++j)
      if (counts[j] == n) out[j] += coefficient * (group_values_.transpose() * weight[static_cast<std::size_t>(n)]).maxCoeff();
    if (n == deepest) return;
    for (std::size_t t = from; t < types.size(); ++t) {
      ++of_type[t];
      weight[static_cast<std::size_t>(n) + 1] = weight[static_cast<std::size_t>(n)].cwiseProduct(group_probability_.col(static_cast<Eigen::Index>(t)));
      self(self, n + 1, t, coefficient * (n + 1.0) / of_type[t] * types[t].pair_probability);
      --of_type[t];
    }
  };
  visit(visit, 0, 0, 1.0);
  return out;
}

std::vector<double> RepeatedQueries::sampled_best_after(const ProductBelief& belief, int action, const std::vector<int>& counts, int samples,
                                                        Rng& rng) const {
  std::vector<double> sum(counts.size(), 0.0);
  if (counts.empty()) return sum;
  if (samples < 1) throw std::invalid_argument("RepeatedQueries: samples must be >= 1");
  for (int s = 0; s < samples; ++s) {
    const HubState state = belief.sample(rng);
    posteriors_.reset(0, belief);  // slot i: the posterior after i outcomes (reset frees the last sequence's factors)
    std::size_t next = 0;
    for (int i = 1; i <= counts.back(); ++i) {
      const Observation o = model_.sample_observation(state, action, rng);
      posteriors_.derive(i, i - 1, action, o);
      while (next < counts.size() && counts[next] == i) sum[next++] += posteriors_.greedy_value(i);
    }
  }
  for (double& x : sum) x /= samples;
  return sum;
}

RepeatedQueries::Plan RepeatedQueries::best_plan(const ProductBelief& belief, int steps_left, double gamma, int max_repeats) const {
  Plan best;
  for (int a = model_.num_arms(); a < model_.num_actions(); ++a) {
    std::vector<int> counts;
    for (const int m : doubling_counts(max_repeats))
      if (m < steps_left && exact(a, m)) counts.push_back(m);
    const std::vector<double> after = exact_best_after(belief, a, counts);
    for (std::size_t j = 0; j < counts.size(); ++j) {
      const int m = counts[j];
      const double v = fixed_plan_value(model_.query_cost(a), gamma, m, steps_left, after[j]);
      if (v > best.value) best = {a, m, false, v};
    }
  }
  return best;
}

namespace {

// One action of an optimal stopping plan: its outcome types are the columns
// [begin, end) of the chance matrix; step_cost(c) is class c's summed weight
// times what one step of the action costs it (a question's price; minus a
// pull's expected reward).
struct StoppingAction {
  Eigen::Index begin, end;
  Eigen::VectorXd step_cost;
};

// The optimal stopping recursion shared by questions, pulls and cross-checks.
// Classes c of hypotheses act alike: values(c, k) is the class's weight times
// what arm k is worth to it per step (for answers, sum over the class of
// w_h (u_h . d_k); for one arm's distributions d, w_d (u . d) for that arm and
// w_d (u . d_k) for the others), chance(c, t) the chance of outcome type t. After each
// outcome the plan exploits or takes whichever action is worth most. The most
// steps fit kStoppingWork, the steps left and 64-bit keys; 0 when none fits
// (then -inf). `first`, when given, receives the index of the best first action.
double optimal_stopping(const Eigen::MatrixXd& values, const Eigen::MatrixXd& chance, const std::vector<StoppingAction>& actions, int steps_left,
                        double gamma, int max_asks, int* answers, int* first = nullptr) {
  const Eigen::Index classes = values.rows();
  const auto T = static_cast<std::size_t>(chance.cols());
  int most = std::min(max_asks, steps_left);
  while (most > 0 && (multisets_up_to(most, T) * static_cast<double>(classes) > RepeatedQueries::kStoppingWork ||
                      static_cast<double>(T) * std::log2(most + 1.0) >= 63.0))
    --most;
  if (most < 1) return -std::numeric_limits<double>::infinity();
  if (answers) *answers = most;
  // Post-order over multisets in non-decreasing type order: a multiset's children that add a type below
  // its largest lie in earlier, finished branches, so every V(n + e_t) is known when V(n) is taken.
  const auto base = static_cast<std::uint64_t>(most) + 1;
  std::vector<std::uint64_t> step_of_type(T, 1);
  for (std::size_t t = 1; t < T; ++t) step_of_type[t] = step_of_type[t - 1] * base;
  std::unordered_map<std::uint64_t, double> value_of;
  std::vector<Eigen::VectorXd> weight(static_cast<std::size_t>(most) + 1);
  std::vector<std::vector<double>> child(static_cast<std::size_t>(most) + 1, std::vector<double>(T));
  weight[0] = Eigen::VectorXd::Ones(classes);
  const auto visit = [&](const auto& self, int s, std::size_t from, std::uint64_t key) -> double {
    const Eigen::VectorXd& w = weight[static_cast<std::size_t>(s)];
    const double discount = std::pow(gamma, s);
    // Exploiting after these outcomes (not at s = 0: the plan acts at least once).
    const double stop = s == 0 ? -std::numeric_limits<double>::infinity()
                               : discount * discounted_steps(gamma, steps_left - s) * (values.transpose() * w).maxCoeff();
    if (s == most) return value_of[key] = stop;
    std::vector<double>& v = child[static_cast<std::size_t>(s)];
    for (std::size_t t = 0; t < T; ++t) {
      const std::uint64_t next = key + step_of_type[t];
      if (t < from) {
        v[t] = value_of.at(next);
        continue;
      }
      weight[static_cast<std::size_t>(s) + 1] = w.cwiseProduct(chance.col(static_cast<Eigen::Index>(t)));
      v[t] = self(self, s + 1, t, next);
    }
    double best = stop;
    for (std::size_t a = 0; a < actions.size(); ++a) {
      double act = -discount * actions[a].step_cost.dot(w);
      for (Eigen::Index t = actions[a].begin; t < actions[a].end; ++t) act += v[static_cast<std::size_t>(t)];
      if (act > best) {
        best = act;
        if (s == 0 && first) *first = static_cast<int>(a);
      }
    }
    return value_of[key] = best;
  };
  return visit(visit, 0, 0, 0);
}

}  // namespace

RepeatedQueries::Classes RepeatedQueries::answer_classes(const std::vector<OutcomeType>& types) const {
  // Groups with the same chance of every outcome type (c_t P_g(t)) answer alike, so only their summed
  // arm values and mass matter to the recursion.
  const std::size_t T = types.size();
  std::map<std::vector<double>, int> class_of;
  std::vector<double> chances(T);
  std::vector<int> class_of_group(static_cast<std::size_t>(group_values_.rows()));
  for (Eigen::Index g = 0; g < group_values_.rows(); ++g) {
    for (std::size_t t = 0; t < T; ++t) chances[t] = types[t].pair_probability * group_probability_(g, static_cast<Eigen::Index>(t));
    class_of_group[static_cast<std::size_t>(g)] = class_of.emplace(chances, static_cast<int>(class_of.size())).first->second;
  }
  const auto classes = static_cast<Eigen::Index>(class_of.size());
  Classes out{Eigen::MatrixXd::Zero(classes, group_values_.cols()), Eigen::MatrixXd(classes, static_cast<Eigen::Index>(T)),
              Eigen::VectorXd::Zero(classes)};
  for (Eigen::Index g = 0; g < group_values_.rows(); ++g) {
    const int c = class_of_group[static_cast<std::size_t>(g)];
    out.values.row(c) += group_values_.row(g);
    out.mass[c] += group_mass_[g];
  }
  for (const auto& [row, c] : class_of)
    for (std::size_t t = 0; t < T; ++t) out.chance(c, static_cast<Eigen::Index>(t)) = row[t];
  return out;
}

double RepeatedQueries::questions_value(const ProductBelief& belief, const std::vector<int>& actions, int steps_left, double gamma, int max_asks,
                                        int* answers, int* first) const {
  // The actions' outcome types side by side, grouped by the utility vector and every asked teacher's beta.
  std::vector<int> teachers;
  std::vector<OutcomeType> types;
  std::vector<int> asked_of;
  std::vector<StoppingAction> ranges;
  for (const int a : actions) {
    const std::vector<OutcomeType> of_a = outcome_types(a);
    const auto begin = static_cast<Eigen::Index>(types.size());
    types.insert(types.end(), of_a.begin(), of_a.end());
    asked_of.insert(asked_of.end(), of_a.size(), static_cast<int>(teachers.size()));
    teachers.push_back(model_.teacher_of(a));
    ranges.push_back({begin, static_cast<Eigen::Index>(types.size()), {}});
  }
  group(belief, teachers, types, asked_of);
  const Classes c = answer_classes(types);
  for (std::size_t i = 0; i < actions.size(); ++i) ranges[i].step_cost = model_.query_cost(actions[i]) * c.mass;
  int which = -1;
  const double v = optimal_stopping(c.values, c.chance, ranges, steps_left, gamma, max_asks, answers, &which);
  if (first && which >= 0) *first = actions[static_cast<std::size_t>(which)];
  return v;
}

double RepeatedQueries::stopping_value(const ProductBelief& belief, int action, int steps_left, double gamma, int max_asks, int* answers) const {
  if (answers) *answers = 0;
  if (model_.teacher_of(action) < 0 || max_asks < 1 || steps_left < 1) return -std::numeric_limits<double>::infinity();
  return questions_value(belief, {action}, steps_left, gamma, max_asks, answers, nullptr);
}

double RepeatedQueries::cross_check_value(const ProductBelief& belief, int a, int b, int steps_left, double gamma, int max_asks, int* answers,
                                          int* first) const {
  if (answers) *answers = 0;
  if (first) *first = -1;
  const int ta = model_.teacher_of(a), tb = model_.teacher_of(b);
  if (ta < 0 || tb < 0 || ta == tb || max_asks < 1 || steps_left < 1) return -std::numeric_limits<double>::infinity();
  return questions_value(belief, {a, b}, steps_left, gamma, max_asks, answers, first);
}

double RepeatedQueries::pull_stopping_value(const ProductBelief& belief, int arm, int steps_left, double gamma, int max_pulls, int* pulls) const {
  if (pulls) *pulls = 0;
  if (!model_.is_arm(arm) || max_pulls < 1 || steps_left < 1) return -std::numeric_limits<double>::infinity();
  // Classes: the arm's possible distributions. The utilities are independent of the arms under the
  // posterior and pulls say nothing about them, so every value is taken at the mean utility u.
  const auto& grid = model_.grid();
  const Eigen::VectorXd u = belief.mean_utility(), item_values = grid.distributions() * u;  // [d]: u . d
  const Eigen::VectorXd& w = belief.arm_weights(arm);
  std::vector<Eigen::Index> live;
  for (Eigen::Index d = 0; d < w.size(); ++d)
    if (w[d] > 0.0) live.push_back(d);
  const auto classes = static_cast<Eigen::Index>(live.size());
  const int arms = model_.num_arms();
  Eigen::MatrixXd values(classes, arms), chance(classes, grid.num_items());
  Eigen::VectorXd step_cost(classes);
  const Eigen::VectorXd means = belief.arm_value_means();
  for (Eigen::Index c = 0; c < classes; ++c) {
    const Eigen::Index d = live[static_cast<std::size_t>(c)];
    for (int k = 0; k < arms; ++k) values(c, k) = w[d] * (k == arm ? item_values[d] : means[k]);
    chance.row(c) = grid.distributions().row(d);
    step_cost[c] = -w[d] * item_values[d];  // a pull earns its item's value
  }
  return optimal_stopping(values, chance, {{0, chance.cols(), step_cost}}, steps_left, gamma, max_pulls, pulls);
}

RepeatedQueries::Plan RepeatedQueries::best_stopping_plan(const ProductBelief& belief, int steps_left, double gamma, int max_asks,
                                                           StoppingKinds kinds) const {
  Plan best;
  if (max_asks < 1 || steps_left < 1) return best;
  const double exploit = belief.arm_value_means().maxCoeff();
  // Steps spent on answers that say nothing, then exploiting: a question plan must be worth more than that.
  const auto beats_stalling = [&](double v, int a) {
    double stall = -std::numeric_limits<double>::infinity();
    for (int s = 1; s <= std::min(max_asks, steps_left); ++s)
      stall = std::max(stall, fixed_plan_value(model_.query_cost(a), gamma, s, steps_left, exploit));
    return v > stall + 1e-9 * std::max(1.0, std::abs(stall));  // more than by rounding
  };
  int best_question = -1;  // the question with the best plan, guarded or not: where a cross-check starts
  double best_question_value = -std::numeric_limits<double>::infinity();
  for (int a = kinds.pulls ? 0 : model_.num_arms(); a < model_.num_actions(); ++a) {
    int answers = 0;
    if (model_.is_arm(a)) {
      // A pull earns while it teaches: no stall to guard against.
      const double v = pull_stopping_value(belief, a, steps_left, gamma, max_asks, &answers);
      if (v > best.value) best = {a, answers, true, v};
      continue;
    }
    const double v = stopping_value(belief, a, steps_left, gamma, max_asks, &answers);
    if (v > best_question_value) {
      best_question_value = v;
      best_question = a;
    }
    if (beats_stalling(v, a) && v > best.value) best = {a, answers, true, v};
  }
  if (!kinds.cross_checks || best_question < 0) return best;
  // The best question's plan checked against each other teacher asked the same (the same pair when
  // the agent chooses it): worth at least either plan alone, which are among its policies.
  for (int b = model_.num_arms(); b < model_.num_actions(); ++b) {
    if (model_.teacher_of(b) == model_.teacher_of(best_question) || model_.pair_of(b) != model_.pair_of(best_question)) continue;
    int answers = 0, first = -1;
    const double v = cross_check_value(belief, best_question, b, steps_left, gamma, max_asks, &answers, &first);
    if (first >= 0 && beats_stalling(v, best_question) && beats_stalling(v, b) && v > best.value) {
      best = {first, answers, true, v};
      best.partner = first == b ? best_question : b;
    }
  }
  return best;
}

}  // namespace hublab
