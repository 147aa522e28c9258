#include "experiment/summary.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "support/small_scenarios.h"

using namespace hublab;

namespace {
EpisodeRecord record(const std::string& policy, const std::string& task, int run, std::vector<int> codes) {
  EpisodeRecord r;
  r.policy = policy;
  r.task = task;
  r.run = run;
  r.codes = std::move(codes);
  r.utility_estimate = {2, 1, 0.5};
  r.arm_value_estimate = {1.25, 1.0};
  return r;
}
}  // namespace

TEST_CASE("per-episode metrics and aggregates - by hand") {
  // Task t: u = (2, 1, 0.5), arm values (1.25, 1.0); teachers cost 0.1, 0.5, 0; gamma 0.9.
  Scenario sc = testing::irregular_scenario();
  Task t2 = sc.tasks[0];
  t2.name = "t2";
  t2.arms = {{0, 1, 0}, {0.5, 0, 0.5}};  // arm 1 is best here
  const std::vector<Task> tasks = {sc.tasks[0], t2};
  // codes: 0,1 arms; 2,3,4 teachers t1, t2, t0.
  const std::vector<EpisodeRecord> recs = {
      record("A", "t", 0, {0, 3, 0, 1}),  // 1.25, -0.5, 1.25, 1.0
      record("A", "t", 1, {0, 0, 0, 0}),  // 1.25 x 4
      record("A", "t2", 0, {1, 1, 2, 4}),  // 1.25, 1.25, -0.1, 0
      record("B", "t", 0, {1, 1, 1, 1}),
      record("B", "t", 1, {1, 1, 1, 1}),
      record("B", "t2", 0, {0, 0, 0, 0}),
  };
  const ExperimentSummary s = summarize(sc, tasks, {"A", "B"}, 4, recs);
  const PolicySummary& a = *s.find("A");
  const double g = 0.9;
  const double e1 = g * 1.25 - g * g * 0.5 + g * g * g * 1.25 + g * g * g * g * 1.0;
  const double e2 = 1.25 * (g + g * g + g * g * g + g * g * g * g);
  const double e3 = 1.25 * (g + g * g) - 0.1 * g * g * g;
  const double task_t = (e1 + e2) / 2;
  CHECK(a.metric("discounted_return").mean == Approx((e1 + e2 + e3) / 3));
  // SE over the two task means.
  CHECK(a.metric("discounted_return").se_task == Approx(std::abs(task_t - e3) / 2.0));
  CHECK(a.metric("discounted_return").n_tasks == 2);
  CHECK(a.metric("undiscounted_return").mean == Approx((3.0 + 5.0 + 2.4) / 3));
  CHECK(a.metric("best_arm_frac").mean == Approx((2.0 / 4 + 1.0 + 2.0 / 4) / 3));
  CHECK(a.metric("query_frac").mean == Approx((1.0 / 4 + 0 + 2.0 / 4) / 3));
  CHECK(a.metric("return_over_max").mean == Approx((3.0 / 5 + 1.0 + 2.4 / 5) / 3));
  // Queries: one to t2, one to t1, one to t0.
  REQUIRE(a.teacher_share.size() == 3);
  CHECK(a.teacher_share[0] == Approx(1.0 / 3));
  CHECK(a.mean_queries[1] == Approx(1.0 / 3));
  // What the queries cost per episode: t2 (0.5) once, t1 (0.1) once, t0 (0) once, over 3 episodes.
  CHECK(summary_to_json(s, sc)["policies"]["A"]["mean_query_cost"].get<double>() == Approx((0.5 + 0.1 + 0.0) / 3));
  // Curves: step 2 best-arm frequency = (0 + 1 + 1) / 3; query frequency = 1/3.
  CHECK(a.curves.best_arm[1] == Approx(2.0 / 3));
  CHECK(a.curves.query[1] == Approx(1.0 / 3));
  CHECK(a.curves.action[3][1] == Approx(1.0 / 3));
  CHECK(a.curves.discounted_cumulative[3] == Approx((e1 + e2 + e3) / 3));
  // L2 error: exact estimates on task t, arm values swapped on t2.
  CHECK(a.arm_value_l2.median == Approx(0.0));
  CHECK(a.metric("utility_l2").mean == Approx(0.0));

  // Paired by task: A - B.
  const PolicySummary& b = *s.find("B");
  const double b_t = 1.0 * (g + g * g + g * g * g + g * g * g * g);
  CHECK(b.metric("discounted_return").mean == Approx((2 * b_t + b_t) / 3));
  const PairedDifference& d = s.paired.front();
  CHECK(d.a == "A");
  CHECK(d.metric == "discounted_return");
  CHECK(d.mean == Approx(((task_t - b_t) + (e3 - b_t)) / 2));
  CHECK(d.n_tasks == 2);
  CHECK(d.a_better == int(task_t > b_t) + int(e3 > b_t));

  CHECK_THROWS(summarize(sc, tasks, {"A"}, 4, recs));  // a record of unknown policy B
}

TEST_CASE("statistics helpers") {
  CHECK(mean_of({1, 2, 3, 4}) == 2.5);
  CHECK(standard_error({1, 2, 3, 4}) == Approx(std::sqrt(5.0 / 3.0 / 4.0)));
  CHECK(standard_error({7}) == 0.0);
  CHECK(quantile({4, 1, 3, 2}, 0.5) == 2.5);
  CHECK(quantile({4, 1, 3, 2}, 0.25) == Approx(1.75));
}

TEST_CASE("curves past kMaxCurvePoints steps are bin means, with the cumulative return at each bin's end") {
  // Task t: arm values (1.25, 1.0), teacher costs (0.1, 0.5, 0); gamma 0.9.
  const Scenario sc = testing::irregular_scenario();
  const int steps = 2 * kMaxCurvePoints + 1;  // bins of 3 steps; the last point holds 2
  REQUIRE(curve_bin_width(steps) == 3);
  REQUIRE(curve_bin_width(kMaxCurvePoints) == 1);
  std::vector<int> c1, c2;
  for (int t = 0; t < steps; ++t) {
    c1.push_back(t % 3 == 0 ? 2 : 0);  // a query to teacher t1 at the start of each bin
    c2.push_back(t % 2);              // arms 0, 1 alternating
  }
  const ExperimentSummary s = summarize(sc, {sc.tasks[0]}, {"A"}, steps, {record("A", "t", 0, c1), record("A", "t", 1, c2)});
  const Curves& c = s.find("A")->curves;
  const std::size_t points = (steps + 2) / 3;
  REQUIRE(c.t.size() == points);
  REQUIRE(c.query.size() == points);
  REQUIRE(c.action[0].size() == points);
  CHECK(c.t.front() == 3);
  CHECK(c.t.back() == steps);
  // The brute-force per-step means, then averaged bin by bin.
  const double value[] = {1.25, 1.0, -0.1};
  std::vector<double> reward(static_cast<std::size_t>(steps)), query(reward.size()), cumulative(reward.size());
  double disc1 = 0, disc2 = 0, g = 1;
  for (int t = 0; t < steps; ++t) {
    const auto ts = static_cast<std::size_t>(t);
    g *= 0.9;
    disc1 += g * value[c1[ts]];
    disc2 += g * value[c2[ts]];
    reward[ts] = (value[c1[ts]] + value[c2[ts]]) / 2;
    query[ts] = (c1[ts] == 2) / 2.0;
    cumulative[ts] = (disc1 + disc2) / 2;
  }
  for (std::size_t j : {std::size_t(0), std::size_t(17), points - 1}) {
    const int first = static_cast<int>(j) * 3, last = c.t[j];
    double r = 0, q = 0;
    for (int t = first; t < last; ++t) {
      r += reward[static_cast<std::size_t>(t)];
      q += query[static_cast<std::size_t>(t)];
    }
    CHECK(c.expected_reward[j] == Approx(r / (last - first)));
    CHECK(c.query[j] == Approx(q / (last - first)));
    CHECK(c.action[2][j] == Approx(q / (last - first)));
    CHECK(c.discounted_cumulative[j] == Approx(cumulative[static_cast<std::size_t>(last - 1)]));
  }
  CHECK(c.query[points - 1] == Approx(0.25));  // steps 4000 (a query in c1) and 4001
  const nlohmann::json doc = summary_to_json(s, sc);
  CHECK(doc["curve_bin"] == 3);
  CHECK(doc["curve_t"].size() == points);
  CHECK(doc["policies"]["A"]["curves"]["best_arm"].size() == points);
}

TEST_CASE("with hidden betas: the mean probability of each true beta and the expert's share of queries - by hand") {
  // hidden_beta_scenario: teachers t1 (0.7, hidden), t2 (2, known: the expert), t0 (0, hidden); codes 2, 3, 4.
  const Scenario sc = testing::hidden_beta_scenario();
  EpisodeRecord a = record("A", "t", 0, {2, 3, 0, 3});
  EpisodeRecord b = record("A", "t", 1, {3, 4, 1, 1});
  a.true_beta_probability = {{0.5, 0.6, 0.6, 0.7}, {}, {0.5, 0.5, 0.5, 0.5}};
  b.true_beta_probability = {{0.5, 0.5, 0.5, 0.5}, {}, {0.5, 0.4, 0.3, 0.2}};
  const ExperimentSummary s = summarize(sc, {sc.tasks[0]}, {"A"}, 4, {a, b});
  CHECK(s.unknown_betas);
  CHECK(s.expert_teacher == 1);
  const Curves& c = s.find("A")->curves;
  REQUIRE(c.true_beta_probability.size() == 3);
  CHECK(c.true_beta_probability[0] == std::vector<double>{0.5, 0.55, 0.55, 0.6});
  CHECK(c.true_beta_probability[1].empty());
  CHECK(c.true_beta_probability[2][1] == Approx(0.45));
  CHECK(c.true_beta_probability[2][3] == Approx(0.35));
  // Step 1: queries to t1 and t2 (half to the expert); 2: to t2 and t0; 3: none; 4: t2 only.
  REQUIRE(c.expert_share.size() == 4);
  CHECK(c.expert_share[0] == 0.5);
  CHECK(c.expert_share[1] == 0.5);
  CHECK(std::isnan(c.expert_share[2]));
  CHECK(c.expert_share[3] == 1.0);
  const auto doc = summary_to_json(s, sc);
  CHECK(doc["expert_teacher"] == "t2");
  CHECK(doc["policies"]["A"]["curves"]["expert_share"][2].is_null());
  // A record without them is refused.
  CHECK_THROWS_AS(summarize(sc, {sc.tasks[0]}, {"A"}, 4, {record("A", "t", 0, {2, 3, 0, 3})}), std::invalid_argument);
}
