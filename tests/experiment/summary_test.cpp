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
