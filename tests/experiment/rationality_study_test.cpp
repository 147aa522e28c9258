// The rationality study: reproducible from its seed, every run accounted for,
// and bad settings refused by name.
#include "experiment/rationality_study.h"

#include <catch2/catch.hpp>

#include "scenario/scenario_error.h"

using namespace hublab;

TEST_CASE("the rationality study is reproducible and accounts for every run") {
  RationalityStudySettings s;
  s.runs = 12;
  s.steps = 120;
  const auto a = run_rationality_study(s);
  const auto b = run_rationality_study(s);
  CHECK(a.paper_scaled.mean == b.paper_scaled.mean);
  CHECK(a.posterior_scaled.mean == b.posterior_scaled.mean);
  CHECK(a.paper_scaled.n + a.paper_undefined == s.runs);
  CHECK(a.posterior_all_scaled.n == s.runs);
  CHECK(a.paper_scaled_tied_pair.n + a.paper_scaled_untied_pair.n == a.paper_scaled.n);
  CHECK(a.mean_queries > 0.0);
  s.seed = 2;
  CHECK(run_rationality_study(s).posterior_all_scaled.mean != a.posterior_all_scaled.mean);
  const auto json = rationality_study_to_json(a);
  CHECK(json["paper_scaled_mse"]["runs"] == a.paper_scaled.n);
}

TEST_CASE("the rationality study's scenario is the paper's: six utility levels 0..10, free teachers") {
  const Scenario sc = rationality_study_scenario({0.01, 1.0});
  REQUIRE(sc.num_teachers() == 2);
  CHECK(sc.teachers[1].beta == 1.0);
  CHECK(sc.teachers[0].cost == 0.0);
  CHECK(sc.utility_levels[2] == std::vector<double>{0, 2, 4, 6, 8, 10});
}

TEST_CASE("the rationality study refuses settings it cannot score") {
  RationalityStudySettings s;
  s.betas = {0.0, 0.0};
  CHECK_THROWS_WITH(run_rationality_study(s), Catch::Contains("the largest must be above 0"));
  s.betas = {1.0};
  s.runs = 0;
  CHECK_THROWS_AS(run_rationality_study(s), ScenarioError);
}
