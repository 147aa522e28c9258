#include "experiment/plan.h"

#include <algorithm>
#include <map>
#include <tuple>

#include "scenario/scenario_error.h"
#include "scenario/scenario_json.h"

namespace hublab {

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    s.index = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("junk");
    s.count = std::stoi(text.substr(slash + 1), &used);
    if (used != text.size() - slash - 1) throw std::invalid_argument("junk");
  } catch (const std::exception&) {
    throw ScenarioError("--shard", "\"" + text + "\" is not of the form i/n");
  }
  if (s.count < 1 || s.index < 1 || s.index > s.count) throw ScenarioError("--shard", "needs 1 <= i <= n in i/n");
  return s;
}

std::vector<EpisodeKey> plan_episodes(const ExperimentConfig& c) {
  std::vector<EpisodeKey> out;
  for (std::size_t t = 0; t < c.tasks.size(); ++t)
    for (int r = 0; r < c.runs; ++r)
      for (std::size_t p = 0; p < c.policies.size(); ++p) out.push_back({p, t, r});
  return out;
}

void sort_in_plan_order(const ExperimentConfig& cfg, std::vector<EpisodeRecord>& records) {
  using Key = std::tuple<std::string, std::string, int>;
  std::map<Key, std::size_t> position;
  const auto plan = plan_episodes(cfg);
  for (std::size_t i = 0; i < plan.size(); ++i)
    position[{cfg.policies[plan[i].policy], cfg.tasks[plan[i].task].name, plan[i].run}] = i;
  auto at = [&](const EpisodeRecord& r) { return position.at({r.policy, r.task, r.run}); };
  std::sort(records.begin(), records.end(), [&](const EpisodeRecord& a, const EpisodeRecord& b) { return at(a) < at(b); });
}

nlohmann::json config_to_json(const ExperimentConfig& c) {
  nlohmann::json tasks = nlohmann::json::array();
  for (const auto& t : c.tasks) tasks.push_back({{"name", t.name}, {"utility", t.utility}, {"arms", t.arms}});
  return {{"scenario", scenario_to_json(c.scenario)}, {"tasks", tasks},      {"policies", c.policies},
          {"runs", c.runs},                          {"steps", c.steps},   {"seed", c.seed}};
}

ExperimentConfig config_from_json(const nlohmann::json& doc) {
  ExperimentConfig c;
  c.scenario = scenario_from_json(doc.at("scenario"));
  for (const auto& t : doc.at("tasks"))
    c.tasks.push_back({t.at("name").get<std::string>(), t.at("utility").get<std::vector<double>>(),
                       t.at("arms").get<std::vector<std::vector<double>>>()});
  c.policies = doc.at("policies").get<std::vector<std::string>>();
  c.runs = doc.at("runs").get<int>();
  c.steps = doc.at("steps").get<int>();
  c.seed = doc.at("seed").get<std::uint64_t>();
  return c;
}

nlohmann::json record_to_json(const EpisodeRecord& r) {
  return {{"policy", r.policy},
          {"task", r.task},
          {"run", r.run},
          {"sampled_discounted", r.sampled_discounted},
          {"sampled_undiscounted", r.sampled_undiscounted},
          {"utility_estimate", r.utility_estimate},
          {"arm_value_estimate", r.arm_value_estimate},
          {"codes", r.codes}};
}

EpisodeRecord record_from_json(const nlohmann::json& d) {
  EpisodeRecord r;
  r.policy = d.at("policy").get<std::string>();
  r.task = d.at("task").get<std::string>();
  r.run = d.at("run").get<int>();
  r.sampled_discounted = d.at("sampled_discounted").get<double>();
  r.sampled_undiscounted = d.at("sampled_undiscounted").get<double>();
  r.utility_estimate = d.at("utility_estimate").get<std::vector<double>>();
  r.arm_value_estimate = d.at("arm_value_estimate").get<std::vector<double>>();
  r.codes = d.at("codes").get<std::vector<int>>();
  return r;
}

}  // namespace hublab
