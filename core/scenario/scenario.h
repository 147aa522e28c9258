// A HUB as plain data: what a scenario file says, after parsing and before any
// model is built. Field meanings follow Definition 3.1 of the paper; the file
// format is documented in docs/SCENARIO_FORMAT.md.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hublab {

// A Boltzmann-rational teacher: prefers item i over j with probability
// sigmoid(beta * (u_i - u_j)); each query costs `cost` (subtracted from reward).
//
// The agents know `beta` unless `beta_candidates` is given: then the teacher's
// rationality is part of the hidden state (the paper's footnote in section
// 4.2), one of the candidates with the prior `beta_prior`, and `beta` is the
// simulated world's true value, which must be one of the candidates (as a
// task's utilities must lie on the grid). Only the environment reads it then.
struct Teacher {
  std::string name;
  double beta = 0.0;  // rationality, >= 0 (0: answers uniformly at random)
  double cost = 0.0;  // query cost, >= 0
  std::vector<double> beta_candidates;  // empty: beta is known; else at least 2, strictly increasing, each >= 0
  std::vector<double> beta_prior;       // one weight per candidate (empty: uniform)
  bool beta_unknown() const { return !beta_candidates.empty(); }
};

// One ordered comparison the query profile can pose. The answer (label) is 1
// when the second item is preferred, 0 when the first is (PROTOCOL.md section 1).
struct QueryPair {
  int first = 0;
  int second = 1;
  double weight = 1.0;  // relative probability of posing this pair
};

// A simulated world: the true utilities and arm distributions. Must lie on the
// hypothesis grid (the exact belief is defined over the grid).
struct Task {
  std::string name;
  std::vector<double> utility;            // one value per item
  std::vector<std::vector<double>> arms;  // one distribution over items per arm
};

// How the unknown betas are related a priori. Independent: each teacher's
// candidates with its own beta_prior (the default). Distinct: the same weights
// restricted to the profiles in which no two teachers share a beta (known
// betas included), renormalised; with four teachers hidden among four values
// that is "one of each, nobody says who", the world of the paper's instance.
// Under it one teacher's answers say something about the others: a random
// professor's lucky run cannot make a second expert.
enum class BetaProfiles { Independent, Distinct };

// Prior weights. The prior is a product: over utility vectors (itself a product
// of per-item weights over that item's levels) and over each arm's distribution.
// An empty vector means uniform. The unknown betas are part of the utility
// factor (scenario/grid.h), weighted by each teacher's beta_prior and `betas`.
struct Prior {
  std::vector<std::vector<double>> utility;  // [item][level]
  std::vector<std::vector<double>> arms;     // [arm][grid distribution]
  BetaProfiles betas = BetaProfiles::Independent;
};

// Who chooses the pair a query compares: drawn from the query profile (the
// paper's HUB: a query action names a teacher only), or the agent's (a query
// action names the teacher and one of the profile's pairs, in its order; the
// profile's weights then play no part). The likelihood of an answer is the
// same either way: only the actions, and the probability of the pair, differ.
enum class QueryChoice { Profile, Agent };

struct Scenario {
  std::string name;
  std::string description;
  std::vector<std::string> items;
  std::vector<std::string> arms;
  std::vector<Teacher> teachers;
  double discount = 0.99;  // gamma in (0, 1]
  int steps = 1000;        // default episode length
  // Ordered pairs with weights. Empty in a file means the default: uniform over
  // all ordered pairs of distinct items; parsing fills it in.
  std::vector<QueryPair> query_profile;
  QueryChoice query_choice = QueryChoice::Profile;
  // Hypothesis grid: the utility levels of each item (strictly increasing), and
  // the candidate distributions shared by every arm (all points of the simplex
  // whose entries are multiples of 1 / arm_resolution, in lexicographic order,
  // unless given explicitly).
  std::vector<std::vector<double>> utility_levels;
  int arm_resolution = 0;  // 0 when arm_distributions were given explicitly
  std::vector<std::vector<double>> arm_distributions;
  Prior prior;
  std::vector<Task> tasks;  // named simulated worlds; may be empty

  int num_items() const { return static_cast<int>(items.size()); }
  int num_arms() const { return static_cast<int>(arms.size()); }
  int num_teachers() const { return static_cast<int>(teachers.size()); }
};

// A copy of `scenario` without its list of candidate distributions when that
// list is generated (arm_resolution > 0; the list is then implied), with it
// otherwise. Never copies a generated list, which on a large grid is tens of
// megabytes: models keep such a copy (the grid holds the distributions).
Scenario copy_without_generated_list(const Scenario& scenario);

// The query profile every scenario gets by default: each ordered pair (i, j),
// i != j, with weight 1, in the order (0,1), (0,2), ..., (1,0), (1,2), ...
std::vector<QueryPair> uniform_query_profile(int num_items);

// Every distribution over `num_items` items whose entries are multiples of
// 1 / resolution, in ascending lexicographic order (for 3 items at resolution 2:
// [0,0,1], [0,.5,.5], [0,1,0], [.5,0,.5], [.5,.5,0], [1,0,0], the paper's order).
std::vector<std::vector<double>> simplex_grid(int num_items, int resolution);

// The number of such distributions, C(resolution + num_items - 1, num_items - 1),
// as a double so that sizing never overflows.
double simplex_grid_size(int num_items, int resolution);

// The number of utility vectors |U|, the product of the items' level counts,
// as a double for the same reason.
double utility_vector_count(const std::vector<std::vector<double>>& utility_levels);

// The distinct values among all items' utility levels, ascending (equal
// doubles once): an answer's likelihood depends on the items only through these.
std::vector<double> distinct_utility_values(const std::vector<std::vector<double>>& utility_levels);

// The index of the teacher's true beta among its candidates (within 1e-9,
// as grid values are compared); nullopt when it is none of them or known.
std::optional<std::size_t> beta_candidate_index(const Teacher& teacher);

// Whether the prior allows this profile of every teacher's beta (one entry per
// teacher): always under Independent; under Distinct when no two entries are
// within 1e-9 of each other.
bool beta_profile_allowed(BetaProfiles rule, const std::vector<double>& betas);

// The prior probability of each of teacher m's candidate betas (one entry, 1,
// when its beta is known): its beta_prior under Independent; under Distinct the
// marginal of the restricted joint prior, by enumerating the beta profiles.
std::vector<double> prior_beta_marginal(const Scenario& scenario, int teacher);

// What an agent takes teacher m's beta to be before any answer: its beta when
// known, else the prior mean of its candidates under prior_beta_marginal
// (never the hidden truth).
double prior_mean_beta(const Scenario& scenario, int teacher);

// `scenario` with every teacher's rationality hidden among `candidates`
// (uniform prior) and "-hidden-betas" added to its name. The true betas stay
// the scenario's: validate_scenario then requires each to be a candidate.
Scenario with_hidden_betas(Scenario scenario, const std::vector<double>& candidates);

// `scenario` with every teacher's rationality known: teacher m's beta set to
// betas[m] (empty: each keeps its beta), candidates and their prior dropped.
Scenario with_known_betas(Scenario scenario, const std::vector<double>& betas = {});

// The number of beta profiles B: the product of the unknown teachers'
// candidate counts (1 when every beta is known).
double beta_profile_count(const std::vector<Teacher>& teachers);

// The sizes that decide a HUB's memory, as doubles (sizing never overflows):
// |U| utility hypotheses (utility vectors times beta profiles), D candidate distributions per arm, N items, K arms,
// M teachers, |Q| query pairs. D is counted from arm_resolution when the list
// is generated, so the counts can be taken before the list exists.
struct GridCounts {
  double utility_vectors = 0, distributions = 0, items = 0, arms = 0, teachers = 0, pairs = 0;
  double max_levels = 0;  // the most utility levels of any item
  double max_beta_candidates = 1;  // the most candidate betas of any teacher (1: known)
  double beta_profiles = 1;  // combinations of the hidden betas: utility_vectors / beta_profiles are utility vectors proper
  double utility_values = 0;  // distinct values among the items' levels (distinct_utility_values)
};
GridCounts grid_counts(const Scenario& scenario);

}  // namespace hublab
