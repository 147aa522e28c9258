#include "scenario/scenario.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace hublab {

std::vector<QueryPair> uniform_query_profile(int num_items) {
  std::vector<QueryPair> pairs;
  for (int i = 0; i < num_items; ++i)
    for (int j = 0; j < num_items; ++j)
      if (i != j) pairs.push_back({i, j, 1.0});
  return pairs;
}

std::vector<std::vector<double>> simplex_grid(int num_items, int resolution) {
  std::vector<std::vector<double>> out;
  // Exact capacities: the list of a large grid is a sizeable share of a run's memory.
  if (num_items > 0 && resolution > 0) out.reserve(static_cast<std::size_t>(simplex_grid_size(num_items, resolution)));
  std::vector<int> counts(static_cast<std::size_t>(num_items), 0);
  // Fill entries left to right; the last entry takes what remains.
  std::function<void(int, int)> fill = [&](int index, int remaining) {
    if (index == num_items - 1) {
      counts[static_cast<std::size_t>(index)] = remaining;
      std::vector<double> d;
      d.reserve(static_cast<std::size_t>(num_items));
      for (int c : counts) d.push_back(static_cast<double>(c) / resolution);
      out.push_back(std::move(d));
      return;
    }
    for (int c = 0; c <= remaining; ++c) {
      counts[static_cast<std::size_t>(index)] = c;
      fill(index + 1, remaining - c);
    }
  };
  if (num_items > 0 && resolution > 0) fill(0, resolution);
  return out;
}

Scenario copy_without_generated_list(const Scenario& sc) {
  Scenario c;
  // Field by field, so that the list is never copied; a new field must be added here too.
  c.name = sc.name;
  c.description = sc.description;
  c.items = sc.items;
  c.arms = sc.arms;
  c.teachers = sc.teachers;
  c.discount = sc.discount;
  c.steps = sc.steps;
  c.query_profile = sc.query_profile;
  c.query_choice = sc.query_choice;
  c.utility_levels = sc.utility_levels;
  c.arm_resolution = sc.arm_resolution;
  if (sc.arm_resolution == 0) c.arm_distributions = sc.arm_distributions;
  c.prior = sc.prior;
  c.tasks = sc.tasks;
  return c;
}

double simplex_grid_size(int num_items, int resolution) {
  double size = 1.0;  // C(r + n - 1, n - 1) as a running product
  for (int k = 1; k < num_items; ++k) size = size * (static_cast<double>(resolution) + k) / k;  // in doubles: r + k overflows int near 2^31
  return size;
}

double utility_vector_count(const std::vector<std::vector<double>>& utility_levels) {
  double count = 1.0;
  for (const auto& levels : utility_levels) count *= static_cast<double>(levels.size());
  return count;
}

std::optional<std::size_t> beta_candidate_index(const Teacher& t) {
  for (std::size_t c = 0; c < t.beta_candidates.size(); ++c)
    if (std::abs(t.beta_candidates[c] - t.beta) <= 1e-9) return c;
  return std::nullopt;
}

bool beta_profile_allowed(BetaProfiles rule, const std::vector<double>& betas) {
  if (rule == BetaProfiles::Independent) return true;
  for (std::size_t a = 0; a < betas.size(); ++a)
    for (std::size_t b = a + 1; b < betas.size(); ++b)
      if (std::abs(betas[a] - betas[b]) <= 1e-9) return false;
  return true;
}

std::vector<double> prior_beta_marginal(const Scenario& sc, int teacher) {
  const auto& teachers = sc.teachers;
  const Teacher& t = teachers[static_cast<std::size_t>(teacher)];
  if (!t.beta_unknown()) return {1.0};
  auto weight = [](const Teacher& x, std::size_t c) { return x.beta_prior.empty() ? 1.0 : x.beta_prior[c]; };
  std::vector<double> marginal(t.beta_candidates.size(), 0.0);
  if (sc.prior.betas == BetaProfiles::Independent) {
    for (std::size_t c = 0; c < marginal.size(); ++c) marginal[c] = weight(t, c);
  } else {
    // Every profile in mixed radix over the teachers' candidate indices (a known beta has one).
    std::vector<std::size_t> index(teachers.size(), 0);
    std::vector<double> betas(teachers.size());
    for (;;) {
      double w = 1.0;
      for (std::size_t m = 0; m < teachers.size(); ++m) {
        const Teacher& x = teachers[m];
        betas[m] = x.beta_unknown() ? x.beta_candidates[index[m]] : x.beta;
        if (x.beta_unknown()) w *= weight(x, index[m]);
      }
      if (beta_profile_allowed(sc.prior.betas, betas)) marginal[index[static_cast<std::size_t>(teacher)]] += w;
      std::size_t m = 0;
      for (; m < teachers.size(); ++m) {
        const std::size_t n = teachers[m].beta_unknown() ? teachers[m].beta_candidates.size() : 1;
        if (++index[m] < n) break;
        index[m] = 0;
      }
      if (m == teachers.size()) break;
    }
  }
  double total = 0.0;
  for (double w : marginal) total += w;
  for (double& w : marginal) w /= total;
  return marginal;
}

double prior_mean_beta(const Scenario& sc, int teacher) {
  const Teacher& t = sc.teachers[static_cast<std::size_t>(teacher)];
  if (!t.beta_unknown()) return t.beta;
  const std::vector<double> marginal = prior_beta_marginal(sc, teacher);
  double mean = 0.0;
  for (std::size_t c = 0; c < marginal.size(); ++c) mean += marginal[c] * t.beta_candidates[c];
  return mean;
}

Scenario with_hidden_betas(Scenario sc, const std::vector<double>& candidates) {
  sc.name += "-hidden-betas";
  for (auto& t : sc.teachers) {
    t.beta_candidates = candidates;
    t.beta_prior.clear();
  }
  return sc;
}

Scenario with_known_betas(Scenario sc, const std::vector<double>& betas) {
  for (std::size_t m = 0; m < sc.teachers.size(); ++m) {
    if (!betas.empty()) sc.teachers[m].beta = betas[m];
    sc.teachers[m].beta_candidates.clear();
    sc.teachers[m].beta_prior.clear();
  }
  sc.prior.betas = BetaProfiles::Independent;  // nothing hidden to relate
  return sc;
}

std::vector<double> distinct_utility_values(const std::vector<std::vector<double>>& utility_levels) {
  std::vector<double> values;
  for (const auto& levels : utility_levels) values.insert(values.end(), levels.begin(), levels.end());
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  return values;
}

double beta_profile_count(const std::vector<Teacher>& teachers) {
  double count = 1.0;
  for (const auto& t : teachers)
    if (t.beta_unknown()) count *= static_cast<double>(t.beta_candidates.size());
  return count;
}

GridCounts grid_counts(const Scenario& sc) {
  GridCounts g;
  g.beta_profiles = beta_profile_count(sc.teachers);
  g.utility_vectors = utility_vector_count(sc.utility_levels) * g.beta_profiles;
  g.distributions = sc.arm_resolution > 0 ? simplex_grid_size(sc.num_items(), sc.arm_resolution) : static_cast<double>(sc.arm_distributions.size());
  g.items = sc.num_items();
  g.arms = sc.num_arms();
  g.teachers = sc.num_teachers();
  for (const auto& levels : sc.utility_levels) g.max_levels = std::max(g.max_levels, static_cast<double>(levels.size()));
  for (const auto& t : sc.teachers)
    g.max_beta_candidates = std::max(g.max_beta_candidates, static_cast<double>(t.beta_candidates.size()));
  g.utility_values = static_cast<double>(distinct_utility_values(sc.utility_levels).size());
  g.pairs = sc.query_profile.empty() ? g.items * (g.items - 1.0) : static_cast<double>(sc.query_profile.size());
  return g;
}

}  // namespace hublab
