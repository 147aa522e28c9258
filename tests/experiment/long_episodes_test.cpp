// Every policy survives long episodes on every state of a small grid. Long
// episodes drive an arm's posterior onto one candidate distribution until the
// others' weights underflow; an item that candidate never emits then has a
// predictive probability below 1 / DBL_MAX, and a posterior normalised by
// multiplying with its inverse became inf and NaN, which killed `myopic` (15
// of these 36 states failed at 3000 steps) and fed NaN into ATS's leaves.
#include <catch2/catch.hpp>
#include <cmath>

#include "experiment/episode.h"
#include "scenario/scenario_json.h"
#include "scenario/task_select.h"

using namespace hublab;

namespace {

// 2 items with levels {2, 8}, 2 arms at resolution 2: 4 utility vectors x 3^2 arm distributions = 36 states.
Scenario tiny() {
  return parse_scenario(R"({"name": "tiny", "items": ["a", "b"], "arms": ["x", "y"],
    "teachers": [{"name": "noisy", "beta": 0.5, "cost": 0.1}, {"name": "sharp", "beta": 4, "cost": 1}],
    "grid": {"utility_levels": [2, 8], "arm_resolution": 2}})",
                        ValidationLimits{});
}

void run_all_states(const std::string& spec, int steps, int state_stride) {
  const Scenario sc = tiny();
  const PolicyFactory factory(parse_policy_spec(spec), sc);
  const auto model = std::make_shared<const HubModel>(sc, factory.selection());
  for (int s = 1; s <= 36; s += state_stride) {
    const Task task = select_tasks(sc, {std::to_string(s)}).front();
    INFO(spec << " on state " << s);
    EpisodeRecord rec;
    REQUIRE_NOTHROW(rec = run_episode(factory, model, task, 7, 0, steps));
    CHECK(rec.codes.size() == static_cast<std::size_t>(steps));
    CHECK(std::isfinite(rec.sampled_discounted));
    for (double e : rec.utility_estimate) CHECK(std::isfinite(e));
    for (double e : rec.arm_value_estimate) CHECK(std::isfinite(e));
  }
}

}  // namespace

TEST_CASE("every policy runs 3000 steps on every state of a small grid") {
  for (const char* spec : {"random", "random-arms", "oracle", "naive:T=30,teacher=2", "myopic"}) run_all_states(spec, 3000, 1);
}

TEST_CASE("the planners run 2500 steps on states across a small grid") {
  for (const char* spec : {"ats-posterior:queries=20", "ats:queries=20", "ats-general:queries=20"}) run_all_states(spec, 2500, 7);
}
