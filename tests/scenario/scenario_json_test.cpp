#include "scenario/scenario_json.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <functional>

#include "scenario/scenario_error.h"
#include "scenario/validate.h"

using namespace hublab;
using nlohmann::json;

namespace {

json base() {
  return json::parse(R"({
    "name": "base",
    "items": ["x", "y", "z"],
    "arms": ["p", "q"],
    "teachers": [{"name": "a", "beta": 1.0, "cost": 0.5}, {"name": "b", "beta": 3.0}],
    "discount": 0.95,
    "steps": 100,
    "grid": {"utility_levels": [0, 5, 10], "arm_resolution": 2},
    "truth": {"utility": [0, 5, 10], "arms": [[0.5, 0.5, 0], [0, 0, 1]]}
  })");
}

// Applies `patch` to the base document and returns the error's field.
std::string field_of_error(const std::function<void(json&)>& patch) {
  json doc = base();
  patch(doc);
  try {
    scenario_from_json(doc);
  } catch (const ScenarioError& e) {
    return e.field();
  }
  return "(accepted)";
}

}  // namespace

TEST_CASE("a valid scenario parses - with defaults filled in") {
  const Scenario sc = scenario_from_json(base());
  CHECK(sc.items.size() == 3);
  CHECK(sc.teachers[1].cost == 0.0);
  CHECK(sc.query_profile.size() == 6);  // uniform over ordered pairs
  CHECK(sc.arm_distributions.size() == 6);
  CHECK(sc.tasks.size() == 1);
  CHECK(sc.tasks[0].name == "truth");
  CHECK(sc.utility_levels.size() == 3);
}

TEST_CASE("every malformed or inconsistent field is rejected by name") {
  CHECK(field_of_error([](json& d) { d["items"] = json::array(); }) == "items");
  CHECK(field_of_error([](json& d) { d["items"] = "xyz"; }) == "items");
  CHECK(field_of_error([](json& d) { d["items"][2] = "x"; }) == "items[2]");
  CHECK(field_of_error([](json& d) { d["items"][1] = ""; }) == "items[1]");
  CHECK(field_of_error([](json& d) { d["arms"][1] = "p"; }) == "arms[1]");
  CHECK(field_of_error([](json& d) { d["teachers"] = json::array(); }) == "teachers");
  CHECK(field_of_error([](json& d) { d["teachers"][0]["beta"] = -1; }) == "teachers[0].beta");
  CHECK(field_of_error([](json& d) { d["teachers"][1]["cost"] = -0.5; }) == "teachers[1].cost");
  CHECK(field_of_error([](json& d) { d["teachers"][0]["beta"] = "high"; }) == "teachers[0].beta");
  CHECK(field_of_error([](json& d) { d["teachers"][1]["name"] = "a"; }) == "teachers[1].name");
  CHECK(field_of_error([](json& d) { d["teachers"][0]["rationality"] = 1; }) == "teachers[0].rationality");
  CHECK(field_of_error([](json& d) { d["discount"] = 0; }) == "discount");
  CHECK(field_of_error([](json& d) { d["discount"] = 1.5; }) == "discount");
  CHECK(field_of_error([](json& d) { d["steps"] = 0; }) == "steps");
  CHECK(field_of_error([](json& d) { d["steps"] = 2.5; }) == "steps");
  CHECK(field_of_error([](json& d) { d["colour"] = "red"; }) == "colour");
  CHECK(field_of_error([](json& d) { d["grid"]["resolution"] = 2; }) == "grid.resolution");
  CHECK(field_of_error([](json& d) { d["grid"]["arm_distributions"] = {{1, 0, 0}}; }) == "grid");
  CHECK(field_of_error([](json& d) { d["grid"].erase("arm_resolution"); }) == "grid");
  CHECK(field_of_error([](json& d) { d["grid"]["arm_resolution"] = 0; }) == "grid.arm_resolution");
  CHECK(field_of_error([](json& d) { d["grid"]["utility_levels"] = {0, 5, 5}; }) == "grid.utility_levels[0][2]");
  CHECK(field_of_error([](json& d) { d["grid"]["utility_levels"] = {{0, 1}, {0, 1}}; }) == "grid.utility_levels");
  CHECK(field_of_error([](json& d) {
          d["grid"].erase("arm_resolution");
          d["grid"]["arm_distributions"] = {{0.5, 0.5, 0}, {0.2, 0.2, 0.2}, {0, 0, 1}};
        }) == "grid.arm_distributions[1]");
  CHECK(field_of_error([](json& d) {
          d["grid"].erase("arm_resolution");
          d["grid"]["arm_distributions"] = {{0.5, 0.5, 0}, {0.5, 0.5, 0}, {0, 0, 1}};
        }) == "grid.arm_distributions");
  CHECK(field_of_error([](json& d) { d["truth"]["utility"] = {0, 5, 7}; }) == "truth.utility");
  CHECK(field_of_error([](json& d) { d["truth"]["utility"] = {0, 5}; }) == "truth.utility");
  CHECK(field_of_error([](json& d) { d["truth"]["arms"][0] = {0.5, 0.4, 0}; }) == "truth.arms[0]");
  CHECK(field_of_error([](json& d) { d["truth"]["arms"][1] = {0.25, 0.25, 0.5}; }) == "truth.arms[1]");
  CHECK(field_of_error([](json& d) { d["truth"]["arms"] = {{1, 0, 0}}; }) == "truth.arms");
  CHECK(field_of_error([](json& d) { d["query_profile"] = {{{"pair", {"x", "x"}}}}; }) == "query_profile[0].pair");
  CHECK(field_of_error([](json& d) { d["query_profile"] = {{{"pair", {"x", "w"}}}}; }) == "query_profile[0].pair[1]");
  CHECK(field_of_error([](json& d) { d["query_profile"] = {{{"pair", {0, 1}}, {"weight", -1}}}; }) == "query_profile[0].weight");
  CHECK(field_of_error([](json& d) { d["query_profile"] = {{{"pair", {0, 1}}}, {{"pair", {"x", "y"}}}}; }) == "query_profile[1].pair");
  CHECK(field_of_error([](json& d) { d["query_profile"] = {{{"pair", {0, 1}}, {"weight", 0}}}; }) == "query_profile");
  CHECK(field_of_error([](json& d) { d["prior"] = {{"utility", {{1, 1}, {1, 1, 1}, {1, 1, 1}}}}; }) == "prior.utility[0]");
  CHECK(field_of_error([](json& d) { d["prior"] = {{"utility", "flat"}}; }) == "prior.utility");
  CHECK(field_of_error([](json& d) { d["prior"] = {{"arms", {{1, 1, 1, 1, 1, 1}, {1, 1, 1, 1, 1, -1}}}}; }) == "prior.arms[1][5]");
  CHECK(field_of_error([](json& d) { d["prior"] = {{"utility", {{0, 1, 1}, {1, 1, 1}, {1, 1, 1}}}}; }) == "truth.utility");
  CHECK(field_of_error([](json& d) { d["tasks"] = {d["truth"]}; }) == "truth");
  CHECK(field_of_error([](json& d) {
          d["truth"]["name"] = "same";
          d["tasks"] = {d["truth"], d["truth"]};
          d.erase("truth");
        }) == "tasks[1].name");
}

TEST_CASE("malformed JSON and non-finite numbers are rejected") {
  CHECK_THROWS_WITH(parse_scenario("{\"items\": [\"a\", "), Catch::Contains("(document)"));
  // JSON cannot spell NaN or infinity; nlohmann writes them as null, a non-number.
  json doc = base();
  doc["teachers"][0]["beta"] = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(scenario_from_json(doc), Catch::Contains("teachers[0].beta"));
  // A Scenario built in code can hold them: validation catches it.
  Scenario sc = scenario_from_json(base());
  sc.teachers[1].beta = std::nan("");
  CHECK_THROWS_WITH(validate_scenario(sc), Catch::Contains("teachers[1].beta: must be a finite number"));
  sc = scenario_from_json(base());
  sc.utility_levels[0][1] = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(validate_scenario(sc), Catch::Contains("grid.utility_levels[0][1]"));
}

TEST_CASE("grids too large for the memory limit are rejected - large product grids accepted") {
  json doc = base();
  doc["items"] = json::array();
  for (int i = 0; i < 12; ++i) doc["items"].push_back("item" + std::to_string(i));
  doc["grid"]["utility_levels"] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};  // 10^12 utility vectors
  doc.erase("truth");
  CHECK_THROWS_WITH(scenario_from_json(doc), Catch::Contains("grid: the exact belief needs") && Catch::Contains("memory limit"));

  // 6 items at 5 levels, 8 arms at resolution 4: about 10^21 joint states, a small product belief.
  json big = base();
  big["items"] = {"i1", "i2", "i3", "i4", "i5", "i6"};
  big["arms"] = {"a1", "a2", "a3", "a4", "a5", "a6", "a7", "a8"};
  big["grid"] = {{"utility_levels", {0, 1, 2, 3, 4}}, {"arm_resolution", 4}};
  big.erase("truth");
  const Scenario sc = scenario_from_json(big);
  CHECK(belief_memory_bytes(sc) < 2.0 * 1024 * 1024);
  ValidationLimits tight;
  tight.memory_bytes = 1024;
  CHECK_THROWS_WITH(validate_scenario(sc, tight), Catch::Contains("grid"));
}

TEST_CASE("unknown betas: candidates, their prior and the true beta are checked by name") {
  const auto hidden = [](json& d) { d["teachers"][0]["beta_candidates"] = {0.0, 1.0, 4.0}; };
  CHECK(field_of_error(hidden) == "(accepted)");
  CHECK(field_of_error([&](json& d) { hidden(d); d["teachers"][0]["beta_prior"] = {1, 0, 1}; }) == "teachers[0].beta");
  CHECK(field_of_error([&](json& d) { hidden(d); d["teachers"][0]["beta"] = 2.0; }) == "teachers[0].beta");
  CHECK(field_of_error([&](json& d) { hidden(d); d["teachers"][0]["beta_prior"] = {1, 1}; }) == "teachers[0].beta_prior");
  CHECK(field_of_error([&](json& d) { hidden(d); d["teachers"][0]["beta_prior"] = {1, -1, 1}; }) == "teachers[0].beta_prior[1]");
  CHECK(field_of_error([&](json& d) { hidden(d); d["teachers"][0]["beta_prior"] = "flat"; }) == "teachers[0].beta_prior");
  CHECK(field_of_error([](json& d) { d["teachers"][0]["beta_candidates"] = {1.0}; }) == "teachers[0].beta_candidates");
  CHECK(field_of_error([](json& d) { d["teachers"][0]["beta_candidates"] = {1.0, 0.5}; }) == "teachers[0].beta_candidates[1]");
  CHECK(field_of_error([](json& d) { d["teachers"][0]["beta_candidates"] = {-1.0, 1.0}; }) == "teachers[0].beta_candidates[0]");
  CHECK(field_of_error([](json& d) { d["teachers"][0]["beta_candidates"] = "some"; }) == "teachers[0].beta_candidates");
  CHECK(field_of_error([](json& d) { d["teachers"][1]["beta_prior"] = {1, 1}; }) == "teachers[1].beta_prior");
  const Scenario sc = scenario_from_json([&] { json d = base(); hidden(d); d["teachers"][1]["beta_candidates"] = {3.0, 30.0}; return d; }());
  CHECK(grid_counts(sc).utility_vectors == 27.0 * 3 * 2);
  CHECK(prior_mean_beta(sc, 0) == Approx(5.0 / 3.0));
  CHECK(prior_mean_beta(sc, 1) == Approx(16.5));
  json out = scenario_to_json(sc);
  CHECK(out["teachers"][0]["beta_prior"] == "uniform");
  CHECK(scenario_to_json(scenario_from_json(out)) == out);
}

TEST_CASE("prior.betas: distinct is checked by name and written only when asked") {
  const auto hidden = [](json& d) {
    d["teachers"][0]["beta_candidates"] = {0.0, 1.0, 3.0};
    d["prior"]["betas"] = "distinct";
  };
  CHECK(field_of_error(hidden) == "(accepted)");
  CHECK(field_of_error([](json& d) { d["prior"]["betas"] = "distinct"; }) == "prior.betas");  // nothing hidden
  CHECK(field_of_error([](json& d) { d["prior"]["betas"] = "joint"; }) == "prior.betas");
  CHECK(field_of_error([](json& d) { d["prior"]["betas"] = 1; }) == "prior.betas");
  // Both true betas 3: the truth would have prior probability zero.
  CHECK(field_of_error([&](json& d) { hidden(d); d["teachers"][0]["beta"] = 3.0; }) == "prior.betas");
  json same = base();
  hidden(same);
  same["teachers"][0]["beta"] = 3.0;
  CHECK_THROWS_WITH(scenario_from_json(same), Catch::Contains("\"a\" and \"b\" share beta 3"));
  json d = base();
  hidden(d);
  const Scenario sc = scenario_from_json(d);
  CHECK(sc.prior.betas == BetaProfiles::Distinct);
  const json out = scenario_to_json(sc);
  CHECK(out["prior"]["betas"] == "distinct");
  CHECK(scenario_to_json(scenario_from_json(out)) == out);
  CHECK(!scenario_to_json(scenario_from_json(base()))["prior"].contains("betas"));  // the default is not written
  // Knowing every beta drops the rule (nothing is hidden to relate).
  CHECK(with_known_betas(sc).prior.betas == BetaProfiles::Independent);
  // Teacher a's marginal: b (known, 3) rules out a = 3; a's candidates 0 and 1 stay equal.
  CHECK(prior_beta_marginal(sc, 0) == std::vector<double>{0.5, 0.5, 0.0});
  CHECK(prior_mean_beta(sc, 0) == Approx(0.5));
}

TEST_CASE("scenario_to_json round-trips every field") {
  json doc = base();
  doc["query_profile"] = {{{"pair", {"z", "x"}}, {"weight", 2.5}}, {{"pair", {"x", "y"}}}};
  doc["prior"] = {{"utility", {{1, 2, 3}, {1, 1, 1}, {3, 2, 1}}}, {"arms", "uniform"}};
  const Scenario sc = scenario_from_json(doc);
  const json out = scenario_to_json(sc);
  CHECK(out["query_profile"][0]["weight"] == 2.5);
  CHECK(out["prior"]["utility"][2][0] == 3);
  CHECK(scenario_to_json(scenario_from_json(out)) == out);
}

TEST_CASE("a grid too large is rejected from its counts, before it is built") {
  // 10 items at resolution 19: C(28, 9) = 6,906,900 distributions per arm. Building
  // them first took 18 s and 2.2 GB; the counts say 1.49 GiB at once.
  const std::string text = R"({"items": ["a","b","c","d","e","f","g","h","i","j"], "arms": ["x", "y"],
    "teachers": [{"beta": 1}], "grid": {"utility_levels": [0, 1], "arm_resolution": 19}})";
  ValidationLimits limits;
  limits.memory_bytes = std::uint64_t(600) << 20;
  CHECK_THROWS_WITH(parse_scenario(text, limits), "grid: the exact belief needs 1.49 GiB, more than the memory limit of 600 MiB");
  // The estimate from the counts equals the one from the built scenario, but
  // for the model's answer table (one teacher: 3 x 3 likelihoods in one vector)
  // and the query profile (uniform over 3 items: 6 ordered pairs).
  const Scenario small = parse_scenario(R"({"items": ["a","b","c"], "arms": ["x"], "teachers": [{"beta": 1}],
    "grid": {"utility_levels": [0, 1, 2], "arm_resolution": 4}})", ValidationLimits{});
  CHECK(belief_memory_bytes(small) == belief_memory_bytes(27.0, 15.0, 3.0, 1.0) + 40.0 + 8.0 * 9.0 + query_profile_bytes(6.0));
}

TEST_CASE("a query profile too large is rejected before its pairs are made") {
  // 3,000 items, one utility level each: a tiny belief, but "uniform" asks for
  // 8,997,000 ordered pairs (about 3.35 GiB with their JSON copies); they were
  // made first, and in the browser the module died making them.
  std::string items;
  for (int i = 0; i < 3000; ++i) items += (i ? ",\"" : "\"") + std::to_string(i) + "\"";
  const std::string text = R"({"items": [)" + items + R"(], "arms": ["x"], "teachers": [{"beta": 1}],
    "grid": {"utility_levels": [0], "arm_resolution": 1}})";
  ValidationLimits limits;
  ValidationLimits browser;
  browser.memory_bytes = ValidationLimits::kBrowserMemoryBytes;
  CHECK_THROWS_WITH(parse_scenario(text, browser), "query_profile: 8997000 pairs need about 3.35 GiB, more than the memory limit of 1 GiB: list fewer pairs");
}
