// Define a HUB in code, let ATS learn it for some steps, print the belief.
//
// Three dishes with hidden utilities, two cafeterias that serve them in
// hidden proportions, and two tasters: a careless one who is cheap and a
// careful one who costs more. The agent either eats at a cafeteria (earning
// the dish's utility without seeing it) or pays a taster to compare two dishes.
#include <hublab/hublab.h>

#include <cstdio>
#include <memory>

int main() {
  using namespace hublab;
  Scenario hub;
  hub.name = "cafeterias";
  hub.items = {"soup", "curry", "salad"};
  hub.arms = {"north", "south"};
  hub.teachers = {{"careless", 0.2, 0.05}, {"careful", 4.0, 0.5}};
  hub.discount = 0.98;
  hub.steps = 200;
  hub.query_profile = uniform_query_profile(3);
  hub.utility_levels = {{0, 2, 4}, {0, 2, 4}, {0, 2, 4}};
  hub.arm_resolution = 2;
  hub.arm_distributions = simplex_grid(3, 2);
  hub.tasks = {{"today", {4, 0, 2}, {{0.5, 0.5, 0}, {0, 0.5, 0.5}}}};
  try {
    validate_scenario(hub);
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "invalid HUB: %s\n", e.what());
    return 2;
  }

  const PolicyFactory ats(parse_policy_spec("ats-posterior:queries=300"), hub);
  auto model = std::make_shared<const HubModel>(hub, ats.selection());
  Episode episode(model, ats, hub.tasks[0], /*master_seed=*/7, /*run=*/0, hub.steps);
  while (!episode.done()) {
    const StepTrace& s = episode.step();
    if (s.t <= 5 || s.t % 50 == 0)
      std::printf("t=%3d  %-14s -> %s\n", s.t, model->action_name(s.action).c_str(), model->observation_text(s.observation).c_str());
  }

  const BeliefSummary b = summarize_belief(episode.belief());
  std::printf("\nafter %d steps (entropy %.3f nats):\n", episode.t(), b.entropy);
  for (int i = 0; i < hub.num_items(); ++i)
    std::printf("  %-6s utility %.2f +- %.2f (true %.0f)\n", hub.items[i].c_str(), b.mean_utility[i], b.utility_sd[i], hub.tasks[0].utility[i]);
  for (int k = 0; k < hub.num_arms(); ++k)
    std::printf("  %-6s value %.2f +- %.2f (true %.1f), P(best) %.3f\n", hub.arms[k].c_str(), b.arm_value_mean[k], b.arm_value_sd[k],
                model->grid().arm_value(episode.truth(), k), b.arm_best_probability[k]);
  std::printf("best arm: %s\n", hub.arms[b.best_arm].c_str());
  return 0;
}
