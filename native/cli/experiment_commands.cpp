// hublab experiment SCENARIO: tasks x runs x policies on all cores, resumable
// and shardable; hublab merge: joins shards and summarises.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>
#include <tuple>

#include "cli/commands.h"
#include "cli/output_file.h"
#include "cli/scenario_source.h"
#include "cli/validators.h"
#include "experiment/plan.h"
#include "experiment/run_memory.h"
#include "experiment/suites.h"
#include "experiment/summary.h"
#include "api/version.h"
#include "report/report_html.h"
#include "report/summary_table.h"
#include "runner/interrupt.h"
#include "runner/parallel_episodes.h"
#include "runner/progress.h"
#include "runner/results_file.h"
#include "scenario/scenario_error.h"
#include "scenario/task_select.h"
#include "scenario/validate.h"

namespace hublab::cli {
namespace {

namespace fs = std::filesystem;

struct ExperimentArgs {
  std::string scenario;
  std::vector<std::string> policies;
  std::string suite = "main";
  std::vector<std::string> tasks = {"all"};
  int runs = 25;
  int steps = 0;
  std::uint64_t seed = 1;
  int jobs = 0;
  std::string out;
  std::string shard = "1/1";
  bool resume = false;
  bool force = false;
  bool quiet = false;
  double memory_limit = kDefaultMemoryLimitMiB;
  // The cost sweep's knobs (Appendix C): the teachers' costs (empty: the
  // scenario's), then multiplied by cost_scale.
  std::vector<double> costs;
  double cost_scale = 1.0;
  // Section 2 of issue 10: every teacher's beta hidden among these candidates (empty: known).
  std::vector<double> hidden_betas;
};

// The default results folder's name for a scenario name: letters, digits,
// '.', '_' and '-' only, no leading dot, never empty, so that the folder is
// always a child of results/ ("../../x" becomes "x", "/tmp/y" "tmp-y").
std::string folder_name(const std::string& name) {
  std::string out;
  for (const char c : name) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
    if (keep) out += c;
    else if (!out.empty() && out.back() != '-') out += '-';
  }
  while (!out.empty() && (out.front() == '.' || out.front() == '-')) out.erase(out.begin());
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out.empty() ? "scenario" : out;
}

using Key = std::tuple<std::string, std::string, int>;
Key key_of(const EpisodeRecord& r) { return {r.policy, r.task, r.run}; }

// Writes summary.json, table.md and report.html (the figures, self-contained) and prints the table.
void summarize_into(const ExperimentConfig& cfg, std::vector<EpisodeRecord> records, const fs::path& dir) {
  sort_in_plan_order(cfg, records);
  const ExperimentSummary summary = summarize(cfg.scenario, cfg.tasks, cfg.policies, cfg.steps, records);
  nlohmann::json doc = summary_to_json(summary, cfg.scenario);
  doc["config"] = {{"runs", cfg.runs}, {"seed", cfg.seed}, {"policies", cfg.policies}};
  doc["hublab_version"] = kVersion;
  write_file_atomically((dir / "summary.json").string(), doc.dump(1) + "\n");
  write_file_atomically((dir / "report.html").string(), report_html(doc));
  std::ostringstream markdown;
  print_summary_table(markdown, summary, cfg.scenario, TableFormat::Markdown);
  write_file_atomically((dir / "table.md").string(), markdown.str());
  print_summary_table(std::cout, summary, cfg.scenario);
  std::cout << "\nsummary: " << (dir / "summary.json").string() << ", table: " << (dir / "table.md").string()
            << ", report: " << (dir / "report.html").string() << "\n";
}

// Sets the teachers' costs to `costs` (if given), times `scale`.
void scale_costs(Scenario& sc, const std::vector<double>& costs, double scale) {
  if (!costs.empty() && costs.size() != sc.teachers.size())
    throw ScenarioError("--costs", std::to_string(costs.size()) + " values for " + std::to_string(sc.teachers.size()) + " teachers");
  if (!(scale >= 0.0) || !std::isfinite(scale)) throw ScenarioError("--multipliers", "each must be finite and >= 0");
  for (std::size_t m = 0; m < sc.teachers.size(); ++m) {
    const double base = costs.empty() ? sc.teachers[m].cost : costs[m];
    if (!(base >= 0.0) || !std::isfinite(base)) throw ScenarioError("--costs", "each must be finite and >= 0");
    sc.teachers[m].cost = base * scale;
  }
}

std::vector<PolicyFactory> factories_for(const ExperimentConfig& cfg) {
  std::vector<PolicyFactory> out;
  for (const auto& p : cfg.policies) out.emplace_back(parse_policy_spec(p), cfg.scenario);
  return out;
}

int experiment(const ExperimentArgs& a) {
  // Everything is checked before anything is written.
  ExperimentConfig cfg;
  cfg.scenario = load_scenario(a.scenario, limits_from(a.memory_limit));
  scale_costs(cfg.scenario, a.costs, a.cost_scale);
  if (!a.hidden_betas.empty()) {
    cfg.scenario = with_hidden_betas(cfg.scenario, a.hidden_betas);
    try {
      validate_scenario(cfg.scenario, limits_from(a.memory_limit));
    } catch (const ScenarioError& e) {  // said in the option's terms
      throw ScenarioError("--hide-betas", e.field() + ": " + e.reason());
    }
  }
  cfg.tasks = select_tasks(cfg.scenario, a.tasks);
  cfg.policies = a.policies.empty() ? suite_policies(cfg.scenario, a.suite) : a.policies;
  std::vector<std::string> sorted = cfg.policies;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) throw ScenarioError("--policies", "a policy is listed twice");
  cfg.runs = a.runs;
  cfg.steps = a.steps > 0 ? a.steps : cfg.scenario.steps;
  cfg.seed = a.seed;
  const auto factories = factories_for(cfg);
  const Shard shard = parse_shard(a.shard);
  const fs::path dir = a.out.empty() ? fs::path("results") / folder_name(cfg.scenario.name) : fs::path(a.out);
  const fs::path file = dir / (shard.count == 1 ? std::string("episodes.jsonl")
                                                : "episodes.shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".jsonl");
  const nlohmann::json config_json = nlohmann::json::parse(config_to_json(cfg).dump());

  std::vector<EpisodeRecord> records;
  std::uintmax_t keep = 0;
  const bool exists = fs::exists(file);
  if (exists && !a.resume && !a.force)
    throw ScenarioError("--out", file.string() + " exists: pass --resume to continue it or --force to start over");
  if (exists && a.resume) {
    ResultsContents old = read_results(file.string());
    if (old.config.contains("scenario")) old.config["scenario"].erase("description");  // files written by earlier builds kept it
    if (old.config != config_json)
      throw ScenarioError("--resume", file.string() + " was written by a different configuration (scenario, tasks, policies, runs, steps or seed)");
    if (old.shard != shard.text()) throw ScenarioError("--resume", file.string() + " holds shard " + old.shard + ", not " + shard.text());
    for (const auto& r : old.records) check_record(cfg, r);
    records = std::move(old.records);
    keep = old.complete_bytes;
    if (old.partial_tail) std::cerr << "hublab: dropping the partial last line of " << file.string() << "\n";
  }
  std::map<Key, bool> done;
  for (const auto& r : records) done[key_of(r)] = true;
  const auto plan = plan_episodes(cfg);
  std::vector<EpisodeKey> todo;
  std::size_t in_shard = 0;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (!shard.contains(i)) continue;
    ++in_shard;
    const auto& k = plan[i];
    if (!done.count({cfg.policies[k.policy], cfg.tasks[k.task].name, k.run})) todo.push_back(k);
  }

  const int jobs = a.jobs > 0 ? a.jobs : std::max(1u, std::thread::hardware_concurrency());
  {
    std::vector<const PolicyFactory*> policies;
    for (const auto& f : factories) policies.push_back(&f);
    check_run_memory(cfg.scenario, policies, cfg.steps, std::min<int>(jobs, std::max<std::size_t>(todo.size(), 1)),
                     static_cast<double>(in_shard), limits_from(a.memory_limit));
  }

  fs::create_directories(dir);
  // Starting over (or anew): a summary of other episodes must not stay beside the new results.
  if (!a.resume)
    for (const char* stale : {"summary.json", "table.md", "report.html"}) fs::remove(dir / stale);
  ResultsWriter writer(file.string(), config_json, shard.text(), exists && a.resume, keep);
  if (!a.quiet || in_shard != todo.size())
    std::cerr << "hublab: " << in_shard << " episodes in " << (shard.count > 1 ? "shard " + shard.text() : "the experiment") << ", "
              << (in_shard - todo.size()) << " already done; " << jobs << " jobs; results in " << file.string() << "\n";
  Progress progress("episodes", todo.size(), !a.quiet);
  install_interrupt_handlers();
  try {
    run_episodes(cfg, factories, todo, jobs, [&](const EpisodeRecord& rec) {
      writer.append(rec);
      records.push_back(rec);
      progress.advance();
    });
  } catch (const Interrupted& stop) {
    progress.finish();
    std::cerr << "hublab: interrupted: " << records.size() << " of " << in_shard << " episodes are in " << file.string()
              << "; continue with the same command and --resume\n";
    return 128 + stop.signal;
  }
  progress.finish();
  if (shard.count > 1) {
    std::cout << "shard " << shard.text() << " complete: " << records.size() << " episodes in " << file.string()
              << "\njoin the shards with: hublab merge " << dir.string() << " --out <dir>\n";
    return 0;
  }
  summarize_into(cfg, std::move(records), dir);
  return 0;
}

struct MergeArgs {
  std::vector<std::string> inputs;
  std::string out;
  bool force = false;
};

int merge(const MergeArgs& a) {
  std::vector<std::string> files;
  for (const auto& in : a.inputs) {
    if (fs::is_directory(in)) {
      std::vector<std::string> found;
      for (const auto& e : fs::directory_iterator(in)) {
        const std::string name = e.path().filename().string();
        if (name.rfind("episodes", 0) == 0 && e.path().extension() == ".jsonl") found.push_back(e.path().string());
      }
      std::sort(found.begin(), found.end());
      if (found.empty()) throw ScenarioError("inputs", "no episodes*.jsonl files in " + in);
      files.insert(files.end(), found.begin(), found.end());
    } else {
      files.push_back(in);
    }
  }
  const fs::path dir(a.out);
  const fs::path merged_path = dir / "episodes.jsonl";
  for (const auto& f : files)
    if (fs::exists(merged_path) && fs::equivalent(f, merged_path))
      throw ScenarioError("--out", "an input is the merged output file itself; choose another --out");
  if (fs::exists(merged_path) && !a.force) throw ScenarioError("--out", merged_path.string() + " exists: pass --force to replace it");

  nlohmann::json config;
  std::map<Key, EpisodeRecord> by_key;
  for (const auto& f : files) {
    ResultsContents c = read_results(f);
    if (config.is_null()) config = c.config;
    else if (c.config != config) throw ScenarioError("inputs", f + " belongs to a different experiment than " + files.front());
    const ExperimentConfig file_cfg = config_from_json(c.config);
    for (auto& r : c.records) {
      check_record(file_cfg, r);
      const auto [it, inserted] = by_key.emplace(key_of(r), r);
      if (!inserted && record_to_json(it->second) != record_to_json(r))
        throw ScenarioError("inputs", "two different results for policy " + r.policy + ", task " + r.task + ", run " + std::to_string(r.run));
    }
  }
  const ExperimentConfig cfg = config_from_json(config);
  std::size_t missing = 0;
  std::string example;
  for (const auto& k : plan_episodes(cfg)) {
    const Key key{cfg.policies[k.policy], cfg.tasks[k.task].name, k.run};
    if (!by_key.count(key)) {
      if (missing++ == 0) example = "policy " + std::get<0>(key) + ", task " + std::get<1>(key) + ", run " + std::to_string(k.run);
    }
  }
  if (missing > 0)
    throw ScenarioError("inputs", std::to_string(missing) + " episodes are missing (first: " + example + "): run or resume the missing shards");
  if (by_key.size() != plan_episodes(cfg).size()) throw ScenarioError("inputs", "results for episodes outside the experiment's plan");

  std::vector<EpisodeRecord> records;
  for (auto& [k, r] : by_key) records.push_back(std::move(r));
  sort_in_plan_order(cfg, records);
  fs::create_directories(dir);
  {
    AtomicOutputFile out(merged_path.string());
    out.stream() << nlohmann::json{{"hublab_results", 1}, {"shard", "1/1"}, {"config", config}}.dump() << '\n';
    for (const auto& r : records) out.stream() << record_to_line(r) << '\n';
    out.commit();
  }
  std::cerr << "hublab: merged " << files.size() << " files, " << records.size() << " episodes into " << merged_path.string() << "\n";
  summarize_into(cfg, std::move(records), dir);
  return 0;
}

// hublab cost-sweep (Appendix C): one experiment per multiplier of the
// teachers' costs, each in its own folder (resumable like any experiment),
// then the sweep's table, sweep.json and report.html.
struct CostSweepArgs {
  ExperimentArgs base;
  std::vector<double> multipliers{0.0, 0.25, 0.5, 1.0, 2.0, 4.0};
};

std::string multiplier_text(double m) {
  std::ostringstream s;
  s << m;
  return s.str();
}

int cost_sweep(CostSweepArgs a) {
  if (a.multipliers.empty()) throw ScenarioError("--multipliers", "at least one");
  std::vector<double> sorted = a.multipliers;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) throw ScenarioError("--multipliers", "a multiplier is listed twice");
  const Scenario sc = load_scenario(a.base.scenario, limits_from(a.base.memory_limit));
  if (a.base.costs.empty())  // Appendix C: teacher m costs m (1, 2, 3 for the three professors)
    for (int m = 0; m < sc.num_teachers(); ++m) a.base.costs.push_back(m + 1.0);
  for (double m : a.multipliers) {  // every setting is checked before the first runs
    Scenario check = sc;
    scale_costs(check, a.base.costs, m);
  }
  if (a.base.policies.empty()) a.base.policies = {"ats", "ats-posterior", "myopic", "naive"};
  const fs::path dir = a.base.out.empty() ? fs::path("results") / (folder_name(sc.name) + "-cost-sweep") : fs::path(a.base.out);
  nlohmann::ordered_json doc{{"kind", "cost-sweep"}, {"scenario", sc.name}, {"multipliers", a.multipliers}, {"base_costs", a.base.costs},
                             {"policy_order", a.base.policies}, {"hublab_version", kVersion}};
  std::vector<std::string> teachers;
  for (const auto& t : sc.teachers) teachers.push_back(t.name);
  doc["teachers"] = teachers;
  nlohmann::ordered_json policies = nlohmann::ordered_json::object();
  for (const auto& p : a.base.policies)
    policies[p] = {{"discounted_return", nlohmann::json::array()}, {"se", nlohmann::json::array()}, {"queries_per_episode", nlohmann::json::array()},
                   {"best_arm_frac", nlohmann::json::array()}, {"teacher_share", nlohmann::json::array()}};
  for (double m : a.multipliers) {
    ExperimentArgs e = a.base;
    e.cost_scale = m;
    e.out = (dir / ("x" + multiplier_text(m))).string();
    if (!a.base.quiet) std::cerr << "hublab: cost multiplier " << m << " -> " << e.out << "\n";
    if (const int status = experiment(e); status != 0) return status;  // interrupted: --resume continues the sweep
    std::ifstream in(fs::path(e.out) / "summary.json");
    const nlohmann::ordered_json summary = nlohmann::ordered_json::parse(in);
    doc["tasks"] = summary["tasks"].size();
    doc["runs"] = summary["config"]["runs"];
    doc["steps"] = summary["steps"];
    for (const auto& p : a.base.policies) {
      const auto& metrics = summary["policies"][p]["metrics"];
      policies[p]["discounted_return"].push_back(metrics["discounted_return"]["mean"]);
      policies[p]["se"].push_back(metrics["discounted_return"]["se_task"]);
      policies[p]["queries_per_episode"].push_back(metrics["query_frac"]["mean"].get<double>() * summary["steps"].get<double>());
      policies[p]["best_arm_frac"].push_back(metrics["best_arm_frac"]["mean"]);
      policies[p]["teacher_share"].push_back(summary["policies"][p]["teacher_share"]);
    }
  }
  doc["policies"] = policies;
  std::ostringstream md;
  md << "Cost sweep on " << sc.name << ": teacher costs";
  for (double c : a.base.costs) md << " " << c;
  md << " times the multiplier; mean discounted return +- SE over tasks, and queries per episode\n\n| policy |";
  for (double m : a.multipliers) md << " x" << m << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < a.multipliers.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& p : a.base.policies) {
    md << "| " << p << " |";
    for (std::size_t i = 0; i < a.multipliers.size(); ++i)
      md << std::fixed << std::setprecision(1) << " " << policies[p]["discounted_return"][i].get<double>() << " +- " << policies[p]["se"][i].get<double>()
         << " (" << policies[p]["queries_per_episode"][i].get<double>() << " q) |";
    md << "\n";
  }
  write_file_atomically((dir / "sweep.json").string(), doc.dump(1) + "\n");
  write_file_atomically((dir / "sweep.md").string(), md.str());
  write_file_atomically((dir / "report.html").string(), report_html(nlohmann::json::parse(doc.dump())));
  std::cout << "\n" << md.str() << "\nsweep: " << (dir / "sweep.json").string() << ", table: " << (dir / "sweep.md").string()
            << ", report: " << (dir / "report.html").string() << "\n";
  return 0;
}

}  // namespace

void add_experiment_commands(CLI::App& app, Action& action) {
  static ExperimentArgs a;
  auto* cmd = app.add_subcommand("experiment", "Run tasks x runs x policies on all cores, resumably, and summarise");
  cmd->add_option("scenario", a.scenario, "Preset name or scenario file")->required();
  cmd->add_option("-p,--policies", a.policies, "Policy specifications (default: those of --suite)");
  cmd->add_option("--suite", a.suite,
                  "Named policy list: main (every algorithm of the paper, ats-posterior, myopic, oracle), baselines "
                  "(with the original code's naive), selection (specific vs general, section 5.2), rollouts (Appendix B)")
      ->capture_default_str()
      ->check(CLI::IsMember([] {
        std::vector<std::string> names;
        for (const auto& suite : list_suites()) names.push_back(suite.name);
        return names;
      }()));
  cmd->add_option("-t,--tasks", a.tasks, "Tasks: all, task names or 1-based state indices")->capture_default_str();
  cmd->add_option("-r,--runs", a.runs, "Runs per task")->capture_default_str()->check(CLI::Range(1, 1'000'000));
  cmd->add_option("-n,--steps", a.steps, "Steps per episode (default: the scenario's)")->check(CLI::Range(1, 10'000'000));
  cmd->add_option("--hide-betas", a.hidden_betas,
                  "Hide every teacher's beta among these candidates (uniform prior; each true beta must be one): the agents "
                  "learn who is an expert. Results go to results/<scenario>-hidden-betas")
      ->expected(2, 64);
  cmd->add_option("-s,--seed", a.seed, "Master seed: with the task and run it fixes each episode")->capture_default_str()->check(seed_up_to());
  cmd->add_option("-j,--jobs", a.jobs, "Worker threads (default: all cores)")->check(CLI::Range(1, 4096));
  cmd->add_option("-o,--out", a.out, "Results folder (default: results/<scenario name>)");
  cmd->add_option("--shard", a.shard, "Run only part i of n (1-based) of the episodes")->capture_default_str();
  cmd->add_flag("--resume", a.resume, "Continue an interrupted run from its results file");
  cmd->add_flag("--force", a.force, "Start over, replacing an existing results file");
  cmd->add_flag("-q,--quiet", a.quiet, "No progress output");
  add_memory_limit_option(*cmd, a.memory_limit);
  cmd->callback([&action] {
    if (a.resume && a.force) throw CLI::ValidationError("--resume and --force exclude each other");
    action = [] { return experiment(a); };
  });

  static CostSweepArgs c;
  auto* cs = app.add_subcommand("cost-sweep", "Appendix C: the experiment at each multiple of the teachers' costs, one folder each, and their sweep");
  cs->add_option("scenario", c.base.scenario, "Preset name or scenario file")->required();
  cs->add_option("--multipliers", c.multipliers, "Cost multipliers")->capture_default_str()->expected(1, 64);
  cs->add_option("--costs", c.base.costs, "The teachers' costs before the multiplier (default: 1, 2, ..: teacher m costs m)")->expected(1, 64);
  cs->add_option("-p,--policies", c.base.policies, "Policy specifications (default: ats ats-posterior myopic naive)");
  cs->add_option("-t,--tasks", c.base.tasks, "Tasks: all, task names or 1-based state indices")->capture_default_str();
  cs->add_option("-r,--runs", c.base.runs, "Runs per task")->capture_default_str()->check(CLI::Range(1, 1'000'000));
  cs->add_option("-n,--steps", c.base.steps, "Steps per episode (default: the scenario's)")->check(CLI::Range(1, 10'000'000));
  cs->add_option("-s,--seed", c.base.seed, "Master seed")->capture_default_str()->check(seed_up_to());
  cs->add_option("-j,--jobs", c.base.jobs, "Worker threads (default: all cores)")->check(CLI::Range(1, 4096));
  cs->add_option("-o,--out", c.base.out, "Results folder (default: results/<scenario name>-cost-sweep)");
  cs->add_flag("--resume", c.base.resume, "Continue an interrupted sweep");
  cs->add_flag("--force", c.base.force, "Start over");
  cs->add_flag("-q,--quiet", c.base.quiet, "No progress output");
  add_memory_limit_option(*cs, c.base.memory_limit);
  cs->callback([&action] {
    if (c.base.resume && c.base.force) throw CLI::ValidationError("--resume and --force exclude each other");
    action = [] { return cost_sweep(c); };
  });

  static MergeArgs m;
  auto* mc = app.add_subcommand("merge", "Join the shards of an experiment and summarise them");
  mc->add_option("inputs", m.inputs, "Results files or folders holding episodes*.jsonl")->required();
  mc->add_option("-o,--out", m.out, "Folder for the merged episodes.jsonl and summary.json")->required();
  mc->add_flag("--force", m.force, "Replace an existing merged file");
  mc->callback([&action] { action = [] { return merge(m); }; });
}

}  // namespace hublab::cli
