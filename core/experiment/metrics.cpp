#include "experiment/metrics.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace hublab {
namespace {

double l2(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

const std::vector<MetricSpec> kMetrics = {
    {"discounted_return", "sum over t = 1..T of gamma^t r_t, r_t the expected reward of step t (the paper's convention)", true,
     [](const EpisodeOutcome& o) { return o.discounted; }},
    {"undiscounted_return", "sum over t of r_t", true, [](const EpisodeOutcome& o) { return o.undiscounted; }},
    {"return_over_max", "undiscounted return over T times the best arm's value (undefined when that value is not positive)", false,
     [](const EpisodeOutcome& o) { return o.best_value > 0 ? o.undiscounted / (o.steps * o.best_value) : std::nan(""); }},
    {"best_arm_frac", "fraction of steps that pulled a best arm", false, [](const EpisodeOutcome& o) { return o.best_all / o.steps; }},
    {"best_arm_frac_first100", "the same over the first 100 steps (every step of a shorter episode)", false, [](const EpisodeOutcome& o) { return o.best_first / o.window; }},
    {"best_arm_frac_last100", "the same over the last 100 steps (every step of a shorter episode)", false, [](const EpisodeOutcome& o) { return o.best_last / o.window; }},
    {"query_frac", "fraction of steps that asked a teacher", false, [](const EpisodeOutcome& o) { return o.query_all / o.steps; }},
    {"query_frac_first100", "the same over the first 100 steps (every step of a shorter episode)", false, [](const EpisodeOutcome& o) { return o.query_first / o.window; }},
    {"query_frac_last100", "the same over the last 100 steps (every step of a shorter episode)", false, [](const EpisodeOutcome& o) { return o.query_last / o.window; }},
    {"sampled_discounted_return", "sum over t of gamma^t times what step t earned: the drawn item's utility, or minus the cost", false,
     [](const EpisodeOutcome& o) { return o.record.sampled_discounted; }},
    {"sampled_undiscounted_return", "the same without the discount", false,
     [](const EpisodeOutcome& o) { return o.record.sampled_undiscounted; }},
    {"utility_l2", "L2 distance of the policy's final utility estimate from the true utilities", false,
     [](const EpisodeOutcome& o) { return l2(o.record.utility_estimate, o.true_utility); }},
    {"arm_value_l2", "L2 distance of the policy's final arm-value estimate from the true arm values", false,
     [](const EpisodeOutcome& o) { return l2(o.record.arm_value_estimate, o.true_arm_values); }},
};

}  // namespace

const std::vector<MetricSpec>& metric_table() { return kMetrics; }

std::size_t metric_index(std::string_view name) {
  for (std::size_t i = 0; i < kMetrics.size(); ++i)
    if (kMetrics[i].name == name) return i;
  throw std::out_of_range("no metric " + std::string(name));
}

}  // namespace hublab
