#include "scenario/scenario.h"

#include <catch2/catch.hpp>

#include "scenario/presets.h"
#include "scenario/scenario_json.h"
#include "support/small_scenarios.h"

using namespace hublab;
TEST_CASE("copy_without_generated_list keeps every field but a generated list") {
  // Every field the file format writes survives the copy (the defaults and the others).
  for (const Scenario& generated : {load_preset("paper-recommendation"), testing::with_agent_choice(load_preset("paper-recommendation"))}) {
    REQUIRE(generated.arm_resolution > 0);
    const Scenario g = copy_without_generated_list(generated);
    CHECK(g.arm_distributions.empty());
    CHECK(scenario_to_json(g) == scenario_to_json(generated));  // the list is implied by arm_resolution
  }
  Scenario explicit_list = testing::irregular_scenario();
  explicit_list.arm_resolution = 0;  // the same list, given explicitly
  const Scenario e = copy_without_generated_list(explicit_list);
  CHECK(e.arm_distributions == explicit_list.arm_distributions);
  CHECK(scenario_to_json(e) == scenario_to_json(explicit_list));
}
