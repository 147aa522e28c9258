// hublab run SCENARIO: one episode with its per-step trace.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/output_file.h"
#include "cli/scenario_source.h"
#include "experiment/episode.h"
#include "policy/registry.h"
#include "runner/parallel_episodes.h"
#include "scenario/scenario_error.h"
#include "scenario/task_select.h"

namespace hublab::cli {
namespace {

struct RunArgs {
  std::string scenario;
  std::string policy = "random";
  std::string task;
  std::uint64_t seed = 1;
  int steps = 0;
  int run = 0;
  std::string format = "csv";
  std::string out;
  double memory_limit = 4096;
};

std::string observation_text(const Scenario& sc, const Observation& obs) {
  if (!obs.is_query()) return sc.items[static_cast<std::size_t>(obs.item)];
  const auto& q = sc.query_profile[static_cast<std::size_t>(obs.pair)];
  const int winner = obs.label == 1 ? q.second : q.first;
  const int loser = obs.label == 1 ? q.first : q.second;
  return sc.teachers[static_cast<std::size_t>(obs.teacher)].name + ": " + sc.items[static_cast<std::size_t>(winner)] + " > " +
         sc.items[static_cast<std::size_t>(loser)];
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

int run(const RunArgs& a) {
  const Scenario sc = load_scenario(a.scenario, limits_from(a.memory_limit));
  const PolicyFactory factory(parse_policy_spec(a.policy), sc);
  if (a.task.empty() && sc.tasks.empty())
    throw ScenarioError("--task", "the scenario lists no tasks: give a state index with --task");
  const Task task = a.task.empty() ? sc.tasks.front() : select_tasks(sc, {a.task}).front();
  const int steps = a.steps > 0 ? a.steps : sc.steps;
  const HubModel model(sc, factory.selection());

  std::unique_ptr<AtomicOutputFile> file;
  if (!a.out.empty()) file = std::make_unique<AtomicOutputFile>(a.out);
  std::ostream& out = file ? file->stream() : std::cout;
  out.precision(10);
  const bool csv = a.format == "csv";
  if (csv) {
    out << "t,action,observation,reward,expected_reward,belief_entropy,belief_best_arm";
    for (const auto& item : sc.items) out << "," << csv_field("mean_utility:" + item);
    for (const auto& arm : sc.arms) out << "," << csv_field("arm_value_mean:" + arm) << "," << csv_field("arm_value_sd:" + arm);
    out << "\n";
  }
  const EpisodeRecord rec = run_episode(factory, model, task, a.seed, a.run, steps, [&](const StepTrace& s) {
    const ProductBelief& b = *s.belief;
    const Eigen::VectorXd mu = b.mean_utility();
    if (csv) {
      out << s.t << "," << csv_field(model.action_name(s.action)) << "," << csv_field(observation_text(sc, s.observation)) << ","
          << s.reward << "," << s.expected_reward << "," << b.entropy() << ","
          << csv_field(sc.arms[static_cast<std::size_t>(b.best_arm())]);
      for (Eigen::Index i = 0; i < mu.size(); ++i) out << "," << mu[i];
      for (int k = 0; k < sc.num_arms(); ++k) out << "," << b.arm_value_mean(k) << "," << b.arm_value_sd(k);
      out << "\n";
      return;
    }
    nlohmann::ordered_json j{{"t", s.t}, {"action", s.action}, {"action_name", model.action_name(s.action)},
                     {"observation", observation_text(sc, s.observation)}, {"reward", s.reward},
                     {"expected_reward", s.expected_reward}, {"belief_entropy", b.entropy()}, {"belief_best_arm", b.best_arm()}};
    if (s.observation.is_query())
      j["query"] = {{"pair", s.observation.pair}, {"label", s.observation.label}, {"teacher", s.observation.teacher}};
    else
      j["item"] = s.observation.item;
    j["mean_utility"] = std::vector<double>(mu.data(), mu.data() + mu.size());
    std::vector<double> means, sds;
    for (int k = 0; k < sc.num_arms(); ++k) {
      means.push_back(b.arm_value_mean(k));
      sds.push_back(b.arm_value_sd(k));
    }
    j["arm_value_mean"] = means;
    j["arm_value_sd"] = sds;
    out << j.dump() << "\n";
  }, steady_seconds);
  if (file) file->commit();
  std::cerr << "task " << rec.task << ", " << steps << " steps: sampled return " << rec.sampled_undiscounted
            << " (discounted " << rec.sampled_discounted << ")\n";
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app, Action& action) {
  static RunArgs args;
  auto* cmd = app.add_subcommand("run", "Run one episode and write its per-step trace");
  cmd->add_option("scenario", args.scenario, "Preset name or scenario file")->required();
  cmd->add_option("-p,--policy", args.policy, "Policy specification, e.g. naive:T=50,teacher=2")->capture_default_str();
  cmd->add_option("-t,--task", args.task, "Task name or 1-based state index (default: the scenario's first task)");
  cmd->add_option("-s,--seed", args.seed, "Master seed")->capture_default_str();
  cmd->add_option("--run", args.run, "Run index (with the seed and task it fixes the episode)")->capture_default_str()->check(CLI::NonNegativeNumber);
  cmd->add_option("-n,--steps", args.steps, "Steps (default: the scenario's)")->check(CLI::Range(1, 10'000'000));
  cmd->add_option("-f,--format", args.format, "Trace format")->capture_default_str()->check(CLI::IsMember({"csv", "jsonl"}));
  cmd->add_option("-o,--out", args.out, "Trace file (default: standard output)");
  add_memory_limit_option(*cmd, args.memory_limit);
  cmd->callback([&action] { action = [] { return run(args); }; });
}

}  // namespace hublab::cli
