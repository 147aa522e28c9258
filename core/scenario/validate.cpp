#include "scenario/validate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <string>

#include "scenario/grid.h"
#include "scenario/scenario_error.h"

namespace hublab {
namespace {

constexpr double kSumTolerance = 1e-9;

std::string at(const std::string& field, std::size_t index) { return field + "[" + std::to_string(index) + "]"; }

// Utilities and costs are rewards: a return adds up to 10^7 of them, and
// variances square them. Beyond 1e15 sums lose every digit below one and a
// cost of 1e308 made action values infinite; rescaling changes no decision.
constexpr double kMaxRewardMagnitude = 1e15;
const char* const kRewardTooLarge = "must lie within [-1e15, 1e15] (rewards are summed over up to 10^7 steps; rescale the utilities and costs together)";

void require_finite(double x, const std::string& field) {
  if (!std::isfinite(x)) throw ScenarioError(field, "must be a finite number (NaN and infinity are not allowed)");
}

void require_names(const std::vector<std::string>& names, const std::string& field, std::size_t minimum) {
  if (names.size() < minimum)
    throw ScenarioError(field, "needs at least " + std::to_string(minimum) + (minimum == 1 ? " entry" : " entries"));
  std::set<std::string> seen;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].empty()) throw ScenarioError(at(field, i), "names must not be empty");
    if (!seen.insert(names[i]).second) throw ScenarioError(at(field, i), "duplicate name \"" + names[i] + "\"");
  }
}

// The sum of finite entries within [0, upper], `length` of them; `what` names
// the entries in messages ("weights", "probabilities").
double checked_sum(const std::vector<double>& x, std::size_t length, double upper, const std::string& what,
                   const std::string& field) {
  if (x.size() != length)
    throw ScenarioError(field, "expected " + std::to_string(length) + " " + what + ", got " + std::to_string(x.size()));
  double total = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    require_finite(x[i], at(field, i));
    if (x[i] < 0.0 || x[i] > upper)
      throw ScenarioError(at(field, i), what + (upper == 1.0 ? " must lie in [0, 1]" : " must be non-negative"));
    total += x[i];
  }
  return total;
}

// Non-negative finite weights with a positive sum, of the expected length.
void require_weights(const std::vector<double>& w, std::size_t length, const std::string& field) {
  const double total = checked_sum(w, length, std::numeric_limits<double>::infinity(), "weights", field);
  if (!(total > 0.0)) throw ScenarioError(field, "weights must have a positive sum");
  if (!std::isfinite(total)) throw ScenarioError(field, "weights sum beyond the range of a double: scale them down (only their ratios matter)");
}

void require_distribution(const std::vector<double>& p, std::size_t num_items, const std::string& field) {
  const double total = checked_sum(p, num_items, 1.0, "probabilities", field);
  if (std::abs(total - 1.0) > kSumTolerance) {
    std::ostringstream s;
    s << "probabilities must sum to 1 (they sum to " << total << ")";
    throw ScenarioError(field, s.str());
  }
}

void validate_grid(const Scenario& sc, const ValidationLimits& limits) {
  const auto n = static_cast<std::size_t>(sc.num_items());
  if (sc.utility_levels.size() != n)
    throw ScenarioError("grid.utility_levels", "expected levels for each of the " + std::to_string(n) + " items");
  for (std::size_t i = 0; i < n; ++i) {
    const auto& lv = sc.utility_levels[i];
    const std::string f = at("grid.utility_levels", i);
    if (lv.empty()) throw ScenarioError(f, "each item needs at least one utility level");
    for (std::size_t l = 0; l < lv.size(); ++l) {
      require_finite(lv[l], at(f, l));
      if (std::abs(lv[l]) > kMaxRewardMagnitude) throw ScenarioError(at(f, l), kRewardTooLarge);
      if (l > 0 && !(lv[l] > lv[l - 1])) throw ScenarioError(at(f, l), "utility levels must be strictly increasing");
    }
  }
  if (sc.arm_distributions.empty()) throw ScenarioError("grid", "needs arm_resolution >= 1 or a non-empty arm_distributions list");
  for (std::size_t d = 0; d < sc.arm_distributions.size(); ++d)
    require_distribution(sc.arm_distributions[d], n, at("grid.arm_distributions", d));
  // A generated simplex grid has no duplicates by construction; a given list may
  // (and a copy of millions of generated rows would double the peak memory).
  if (sc.arm_resolution == 0) {
    std::set<std::vector<double>> seen(sc.arm_distributions.begin(), sc.arm_distributions.end());
    if (seen.size() != sc.arm_distributions.size()) throw ScenarioError("grid.arm_distributions", "contains a distribution twice");
  }
  if (grid_counts(sc).utility_values > static_cast<double>(HypothesisGrid::kMaxUtilityValues))
    throw ScenarioError("grid.utility_levels", "more than " + std::to_string(HypothesisGrid::kMaxUtilityValues) + " distinct utility values among the items' levels");
  check_belief_memory(belief_memory_bytes(sc), limits);
  if (grid_counts(sc).utility_vectors > 4.0e9)
    throw ScenarioError("grid.utility_levels", "more than 2^32 utility hypotheses (utility vectors times the unknown teachers' beta candidates)");
}

// An unknown rationality: candidates strictly increasing and >= 0, the prior
// one weight each, and the true beta one of them with positive prior (else it
// could never be learned).
void validate_beta_candidates(const Teacher& t, const std::string& f) {
  if (!t.beta_unknown()) return;
  const auto& c = t.beta_candidates;
  if (c.size() < 2) throw ScenarioError(f + ".beta_candidates", "needs at least 2 values (a known beta is given as beta alone)");
  for (std::size_t i = 0; i < c.size(); ++i) {
    require_finite(c[i], at(f + ".beta_candidates", i));
    if (c[i] < 0.0) throw ScenarioError(at(f + ".beta_candidates", i), "rationality must be >= 0");
    if (i > 0 && !(c[i] > c[i - 1])) throw ScenarioError(at(f + ".beta_candidates", i), "candidates must be strictly increasing");
  }
  if (!t.beta_prior.empty()) require_weights(t.beta_prior, c.size(), f + ".beta_prior");
  const auto truth = beta_candidate_index(t);
  if (!truth) throw ScenarioError(f + ".beta", "the true beta must be one of beta_candidates");
  if (!t.beta_prior.empty() && t.beta_prior[*truth] == 0.0) throw ScenarioError(f + ".beta", "the true beta has zero prior probability");
}

void validate_prior(const Scenario& sc) {
  const auto& p = sc.prior;
  if (p.betas == BetaProfiles::Distinct) {
    const auto& ts = sc.teachers;
    if (std::none_of(ts.begin(), ts.end(), [](const Teacher& t) { return t.beta_unknown(); }))
      throw ScenarioError("prior.betas", "\"distinct\" needs a teacher with beta_candidates (every beta is known)");
    // The true profile must be one the prior allows, or it could never be learned.
    for (std::size_t a = 0; a < ts.size(); ++a)
      for (std::size_t b = a + 1; b < ts.size(); ++b)
        if (std::abs(ts[a].beta - ts[b].beta) <= 1e-9) {
          std::ostringstream s;
          s << "\"distinct\" gives the true betas zero prior probability: teachers \"" << ts[a].name << "\" and \"" << ts[b].name
            << "\" share beta " << ts[a].beta;
          throw ScenarioError("prior.betas", s.str());
        }
    // Each true beta is a candidate of positive weight (validate_beta_candidates), so the
    // true profile, now allowed, keeps the restricted prior from being empty.
  }
  if (!p.utility.empty()) {
    if (p.utility.size() != sc.utility_levels.size())
      throw ScenarioError("prior.utility", "expected one weight list per item");
    for (std::size_t i = 0; i < p.utility.size(); ++i)
      require_weights(p.utility[i], sc.utility_levels[i].size(), at("prior.utility", i));
  }
  if (!p.arms.empty()) {
    if (p.arms.size() != sc.arms.size()) throw ScenarioError("prior.arms", "expected one weight list per arm");
    for (std::size_t k = 0; k < p.arms.size(); ++k)
      require_weights(p.arms[k], sc.arm_distributions.size(), at("prior.arms", k));
  }
}

void validate_tasks(const Scenario& sc) {
  const HypothesisGrid grid(sc);
  std::set<std::string> names;
  for (std::size_t t = 0; t < sc.tasks.size(); ++t) {
    const auto& task = sc.tasks[t];
    const std::string f = at("tasks", t);
    if (task.name.empty()) throw ScenarioError(f + ".name", "task names must not be empty");
    if (!names.insert(task.name).second) throw ScenarioError(f + ".name", "duplicate task name \"" + task.name + "\"");
    if (task.utility.size() != sc.items.size())
      throw ScenarioError(f + ".utility", "expected " + std::to_string(sc.items.size()) + " values, one per item");
    for (std::size_t i = 0; i < task.utility.size(); ++i) require_finite(task.utility[i], at(f + ".utility", i));
    if (task.arms.size() != sc.arms.size())
      throw ScenarioError(f + ".arms", "expected " + std::to_string(sc.arms.size()) + " distributions, one per arm");
    for (std::size_t k = 0; k < task.arms.size(); ++k) require_distribution(task.arms[k], sc.items.size(), at(f + ".arms", k));
    const HubState s = grid.state_of(task, f);
    // A true state the prior rules out can never be learned: reject it.
    for (int i = 0; i < sc.num_items() && !sc.prior.utility.empty(); ++i)
      if (sc.prior.utility[static_cast<std::size_t>(i)][static_cast<std::size_t>(grid.level_of(s.utility, i))] == 0.0)
        throw ScenarioError(f + ".utility", "has zero prior probability");
    for (std::size_t k = 0; k < s.arms.size() && !sc.prior.arms.empty(); ++k)
      if (sc.prior.arms[k][s.arms[k]] == 0.0) throw ScenarioError(at(f + ".arms", k), "has zero prior probability");
  }
}

}  // namespace

namespace {

// One heap vector of `entries` doubles: 24 bytes of header, about 16 of allocator overhead, 8 per entry.
double vector_bytes(double entries) { return 40.0 + 8.0 * entries; }

}  // namespace

double belief_memory_bytes(const Scenario& sc) {
  const GridCounts g = grid_counts(sc);
  double bytes = belief_memory_bytes(g.utility_vectors, g.distributions, g.items, g.arms);
  // The model keeps its own copy of an explicit list (a generated one it drops) and of an explicit arm prior.
  if (sc.arm_resolution == 0) bytes += g.distributions * vector_bytes(g.items);
  for (const auto& weights : sc.prior.arms) bytes += 2.0 * vector_bytes(static_cast<double>(weights.size()));
  // The model's answer table (model/answer_table.h): per teacher, candidate and pair of distinct utility values.
  bytes += g.teachers * vector_bytes(g.max_beta_candidates * g.utility_values * g.utility_values);
  return bytes + query_profile_bytes(static_cast<double>(sc.query_profile.size()));
}

std::string human_bytes(double bytes) {
  std::ostringstream s;
  s.precision(3);
  if (bytes >= double(1ULL << 30)) s << bytes / double(1ULL << 30) << " GiB";
  else if (bytes >= double(1ULL << 20)) s << bytes / double(1ULL << 20) << " MiB";
  else s << bytes << " bytes";
  return s.str();
}

std::string human_seconds(double seconds) {
  std::ostringstream s;
  s.precision(3);
  if (seconds >= 3600.0) s << seconds / 3600.0 << " h";
  else if (seconds >= 60.0) s << seconds / 60.0 << " min";
  else if (seconds >= 1.0) s << seconds << " s";
  else if (seconds >= 1e-3) s << seconds * 1e3 << " ms";
  else if (seconds >= 1e-6) s << seconds * 1e6 << " us";
  else s << seconds * 1e9 << " ns";
  return s.str();
}

double episode_belief_bytes(double nu, double nd, double n, double k) {
  // The utility weights and a scratch vector (nu each), one weight vector per
  // arm; the best-arm probabilities' order and values (nd each), and the
  // arm-value spread's block of at most 4096 rows of a table.
  return 8.0 * (2.0 * nu + k * nd + 2.0 * nd + std::min(std::max(nu, nd), 4096.0) * n);
}

double belief_memory_bytes(double nu, double nd, double n, double k) {
  // The scenario's list of distributions, one vector each; the grid's utility
  // table (nu x n) and distribution table (nd x n); one episode's belief.
  return nd * vector_bytes(n) + 8.0 * (nu * n + nd * n) + episode_belief_bytes(nu, nd, n, k);
}

double query_profile_bytes(double pairs) { return 400.0 * pairs; }

void check_query_profile_memory(double pairs, const ValidationLimits& limits) {
  const double bytes = query_profile_bytes(pairs);
  if (bytes > static_cast<double>(limits.memory_bytes))
    throw ScenarioError("query_profile", std::to_string(static_cast<long long>(pairs)) + " pairs need about " + human_bytes(bytes) + ", more than the memory limit of " +
                                             human_bytes(static_cast<double>(limits.memory_bytes)) + ": list fewer pairs");
}

void check_belief_memory(double bytes, const ValidationLimits& limits) {
  if (bytes > static_cast<double>(limits.memory_bytes))
    throw ScenarioError("grid", "the exact belief needs " + human_bytes(bytes) + ", more than the memory limit of " +
                                    human_bytes(static_cast<double>(limits.memory_bytes)));
}

void validate_scenario(const Scenario& sc, const ValidationLimits& limits) {
  require_names(sc.items, "items", 2);
  require_names(sc.arms, "arms", 1);
  if (sc.teachers.empty()) throw ScenarioError("teachers", "needs at least 1 entry");
  std::set<std::string> teacher_names;
  for (std::size_t m = 0; m < sc.teachers.size(); ++m) {
    const auto& t = sc.teachers[m];
    const std::string f = at("teachers", m);
    if (t.name.empty()) throw ScenarioError(f + ".name", "names must not be empty");
    if (!teacher_names.insert(t.name).second) throw ScenarioError(f + ".name", "duplicate name \"" + t.name + "\"");
    require_finite(t.beta, f + ".beta");
    if (t.beta < 0.0) throw ScenarioError(f + ".beta", "rationality must be >= 0");
    validate_beta_candidates(t, f);
    require_finite(t.cost, f + ".cost");
    if (t.cost < 0.0) throw ScenarioError(f + ".cost", "query cost must be >= 0");
    if (t.cost > kMaxRewardMagnitude) throw ScenarioError(f + ".cost", kRewardTooLarge);
  }
  require_finite(sc.discount, "discount");
  if (!(sc.discount > 0.0 && sc.discount <= 1.0)) throw ScenarioError("discount", "must lie in (0, 1]");
  if (sc.steps < 1 || sc.steps > limits.max_steps)
    throw ScenarioError("steps", "must lie in [1, " + std::to_string(limits.max_steps) + "]");

  if (sc.query_profile.empty()) throw ScenarioError("query_profile", "needs at least one pair");
  std::set<std::pair<int, int>> pairs;
  double total = 0.0;
  for (std::size_t q = 0; q < sc.query_profile.size(); ++q) {
    const auto& p = sc.query_profile[q];
    const std::string f = at("query_profile", q);
    if (p.first < 0 || p.first >= sc.num_items() || p.second < 0 || p.second >= sc.num_items())
      throw ScenarioError(f + ".pair", "item index out of range");
    if (p.first == p.second) throw ScenarioError(f + ".pair", "a query compares two different items");
    if (!pairs.insert({p.first, p.second}).second) throw ScenarioError(f + ".pair", "the same ordered pair appears twice");
    require_finite(p.weight, f + ".weight");
    if (p.weight < 0.0) throw ScenarioError(f + ".weight", "weights must be non-negative");
    total += p.weight;
  }
  if (!(total > 0.0)) throw ScenarioError("query_profile", "weights must have a positive sum");

  validate_grid(sc, limits);
  check_query_profile_memory(static_cast<double>(sc.query_profile.size()), limits);
  validate_prior(sc);
  validate_tasks(sc);
}

}  // namespace hublab
