#include "experiment/suites.h"

#include "scenario/scenario_error.h"

namespace hublab {

std::vector<SuiteInfo> list_suites() {
  return {{"main", "every algorithm of the paper (ATS as its text describes it and as its code ran), ats-posterior, myopic, oracle"},
          {"baselines", "the baselines, with the original code's naive estimator and pooling"},
          {"selection", "specific vs general teacher selection (section 5.2)"},
          {"rollouts", "the rollout policies of Appendix B"},
          {"unknown-teachers", "a study of four experiments: betas known or hidden, questions drawn or chosen; ats-posterior with and "
                               "without repeated questions, myopic, the bandit baselines (kg, KG(*), ids, thompson), estimate-then-plan, oracle"}};
}

std::vector<std::string> suite_policies(const Scenario& sc, const std::string& suite) {
  const bool paper = sc.name == "paper-recommendation";
  const std::string t = paper ? ",teacher=2" : "";
  if (suite == "main") {
    if (paper)  // ats as the paper's text describes it, and as its code ran (the clairvoyant rollout on its particle filter)
      return {"ats", "ats:rollout=best-arm-particle,belief=particles", "ats-general", "naive:T=50,teacher=2", "naive:T=100,teacher=2", "naive:T=200,teacher=2", "random",
              "random-arms", "ats-posterior", "myopic", "oracle"};
    return {"ats", "ats-general", "naive", "random", "random-arms", "ats-posterior", "myopic", "oracle"};
  }
  if (suite == "baselines")
    return {"random", "random-arms", "naive:T=50" + t, "naive:T=100" + t, "naive:T=200" + t,
            "naive:T=50" + t + ",pool=1,estimator=original", "naive:T=100" + t + ",pool=1,estimator=original",
            "naive:T=200" + t + ",pool=1,estimator=original", "myopic", "oracle"};
  if (suite == "selection") return {"ats", "ats-general", "ats:gamma=1", "ats-general:gamma=1"};
  if (suite == "unknown-teachers")
    return {"ats-posterior", "ats-posterior:repeats=16,stopping=1", "ats-posterior:repeats=8", "myopic", "kg", "kg:repeat=8", "ids", "thompson", "estimate-then-plan", "oracle"};
  if (suite == "rollouts")
    return {"ats:rollout=best-arm", "ats:rollout=best-arm-particle", "ats:rollout=random-arm", "ats:rollout=random-action"};
  throw ScenarioError("--suite", "unknown suite \"" + suite + "\"");
}

}  // namespace hublab
