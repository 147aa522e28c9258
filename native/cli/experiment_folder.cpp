#include "cli/experiment_folder.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "api/version.h"
#include "cli/commands.h"
#include "cli/report_file.h"
#include "cli/scenario_source.h"
#include "cli/validators.h"
#include "experiment/plan.h"
#include "experiment/suites.h"
#include "policy/policy_options.h"
#include "report/summary_table.h"
#include "runner/output_file.h"
#include "scenario/scenario_error.h"
#include "scenario/task_select.h"
#include "scenario/validate.h"

namespace hublab::cli {

namespace fs = std::filesystem;

namespace {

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

constexpr std::size_t kMaxFolderName = 80;  // characters of a default results folder's name

}  // namespace

std::string folder_name(const std::string& name) {
  std::string out;
  for (const char c : name) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
    if (keep) out += c;
    else if (!out.empty() && out.back() != '-') out += '-';
  }
  while (!out.empty() && (out.front() == '.' || out.front() == '-')) out.erase(out.begin());
  while (!out.empty() && out.back() == '-') out.pop_back();
  if (out.size() > kMaxFolderName) {
    std::uint64_t hash = 14695981039346656037ull;  // FNV-1a of the whole name
    for (const char c : name) hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
    out = out.substr(0, kMaxFolderName - 17) + "-" + hex;
  }
  return out.empty() ? "scenario" : out;
}

// Writes summary.json, table.md and report.html (the figures, self-contained) and prints the table.
void write_summary(const ExperimentConfig& cfg, const ExperimentSummary& summary, const fs::path& dir) {
  nlohmann::json doc = summary_to_json(summary, cfg.scenario);
  doc["config"] = {{"runs", cfg.runs}, {"seed", cfg.seed}, {"policies", cfg.policies}};
  doc["hublab_version"] = kVersion;
  write_file_atomically((dir / "summary.json").string(), doc.dump(1) + "\n");
  const std::string report = write_report(dir, doc);
  std::ostringstream markdown;
  print_summary_table(markdown, summary, cfg.scenario, TableFormat::Markdown);
  write_file_atomically((dir / "table.md").string(), markdown.str());
  print_summary_table(std::cout, summary, cfg.scenario);
  std::cout << "\nsummary: " << (dir / "summary.json").string() << ", table: " << (dir / "table.md").string()
            << ", report: " << report << "\n";
}

// What a command of several experiments writes beside their folders, and prints: <stem>.json
// (the data report.html draws), <stem>.md (its table) and report.html.
void write_collection(const fs::path& dir, const std::string& stem, const nlohmann::ordered_json& doc, const std::string& markdown) {
  write_file_atomically((dir / (stem + ".json")).string(), doc.dump(1) + "\n");
  write_file_atomically((dir / (stem + ".md")).string(), markdown);
  const std::string report = write_report(dir, nlohmann::json::parse(doc.dump()));
  std::cout << "\n" << markdown << "\n" << stem << ": " << (dir / (stem + ".json")).string() << ", table: " << (dir / (stem + ".md")).string()
            << ", report: " << report << "\n";
}

// The experiment the options describe: the scenario with its costs and hidden betas, the tasks, the policies.
ExperimentConfig experiment_config(const ExperimentArgs& a, Scenario scenario) {
  ExperimentConfig cfg;
  cfg.scenario = std::move(scenario);
  scale_costs(cfg.scenario, a.costs, a.cost_scale);
  if (!a.costs.empty() || a.cost_scale != 1.0) {
    try {  // a scaled cost must be a cost the scenario could hold (1e308 made action values infinite)
      validate_scenario(cfg.scenario, limits_from(a.memory_limit));
    } catch (const ScenarioError& e) {
      throw ScenarioError(a.cost_scale != 1.0 ? "--multipliers" : "--costs", "x" + format_number(a.cost_scale) + ": " + e.field() + ": " + e.reason());
    }
  }
  if (!a.hidden_betas.empty()) {
    cfg.scenario = with_hidden_betas(cfg.scenario, a.hidden_betas);
    try {
      validate_scenario(cfg.scenario, limits_from(a.memory_limit));
    } catch (const ScenarioError& e) {  // said in the option's terms
      throw ScenarioError("--hide-betas", e.field() + ": " + e.reason());
    }
  }
  if (a.distinct_betas) {
    cfg.scenario.prior.betas = BetaProfiles::Distinct;
    cfg.scenario.name += "-distinct";
    try {
      validate_scenario(cfg.scenario, limits_from(a.memory_limit));
    } catch (const ScenarioError& e) {
      throw ScenarioError("--distinct-betas", e.field() + ": " + e.reason());
    }
  }
  if (a.choose_questions) {
    cfg.scenario.query_choice = QueryChoice::Agent;
    try {  // the larger action space must fit the memory limit too
      validate_scenario(cfg.scenario, limits_from(a.memory_limit));
    } catch (const ScenarioError& e) {
      throw ScenarioError("--choose-questions", e.field() + ": " + e.reason());
    }
  }
  cfg.tasks = select_tasks(cfg.scenario, a.tasks, a.seed);
  cfg.policies = a.policies.empty() ? suite_policies(cfg.scenario, a.suite) : a.policies;
  cfg.runs = a.runs;
  cfg.steps = a.steps > 0 ? a.steps : cfg.scenario.steps;
  cfg.seed = a.seed;
  return cfg;
}

ExperimentConfig experiment_config(const ExperimentArgs& a) { return experiment_config(a, load_scenario(a.scenario, limits_from(a.memory_limit))); }

// Runs the experiment the options describe into its folder and writes its summary there (under the
// results file's lock) once every episode is done; returns it (nullopt for a shard, or when
// interrupted: then `status` is the exit status).
ExperimentRun experiment_run(const ExperimentArgs& a, const ExperimentConfig& cfg, const fs::path& dir) {
  ExperimentRun run;
  run.config = cfg;
  run.shard = parse_shard(a.shard);
  run.results = dir / (run.shard.count == 1 ? std::string("episodes.jsonl")
                                            : "episodes.shard-" + std::to_string(run.shard.index) + "-of-" + std::to_string(run.shard.count) + ".jsonl");
  run.resume = a.resume;
  run.force = a.force;
  run.jobs = a.jobs;
  run.quiet = a.quiet;
  run.limits = limits_from(a.memory_limit);
  return run;
}

std::optional<ExperimentSummary> run_into_folder(const ExperimentArgs& a, const ExperimentConfig& cfg, const fs::path& dir, int& status) {
  const ExperimentRun run = experiment_run(a, cfg, dir);
  ExperimentOutcome out = run_experiment(run);
  status = 0;
  if (out.interrupted) {
    std::cerr << "hublab: interrupted: " << out.records.size() << " of " << out.in_shard << " episodes are in " << run.results.string()
              << "; continue with the same command and --resume\n";
    status = 128 + out.interrupted;
    return std::nullopt;
  }
  if (run.shard.count > 1) {
    std::cout << "shard " << run.shard.text() << " complete: " << out.records.size() << " episodes in " << run.results.string()
              << "\njoin the shards with: hublab merge " << dir.string() << " --out <dir>\n";
    return std::nullopt;
  }
  ExperimentSummary summary = summarize_experiment(cfg, std::move(out.records));
  write_summary(cfg, summary, dir);
  return summary;
}

void add_run_options(CLI::App& cmd, ExperimentArgs& a, const std::string& out_help) {
  cmd.add_option("scenario", a.scenario, "Preset name or scenario file")->required();
  cmd.add_option("-t,--tasks", a.tasks, "Tasks: all, task names, 1-based state indices, or prior:N (N distinct states drawn from the scenario's prior with the master seed, named by index)")->capture_default_str();
  add_episode_options(cmd, a, out_help);
}

// The options of every command that runs experiments, but the scenario and its tasks.
void add_episode_options(CLI::App& cmd, ExperimentArgs& a, const std::string& out_help) {
  cmd.add_option("-r,--runs", a.runs, "Runs per task")->capture_default_str()->transform(integer_in(1, kMaxRuns));
  cmd.add_option("-n,--steps", a.steps, "Steps per episode (default: the scenario's)")->transform(integer_in(1, ValidationLimits::kMaxSteps));
  cmd.add_option("-s,--seed", a.seed, "Master seed: with the task and run it fixes each episode")->capture_default_str()->transform(seed_up_to());
  cmd.add_option("-j,--jobs", a.jobs, "Worker threads (default: all cores)")->transform(integer_in(1, 4096));
  cmd.add_option("-o,--out", a.out, out_help);
  cmd.add_flag("--resume", a.resume, "Continue an interrupted run from its results files");
  cmd.add_flag("--force", a.force, "Start over, replacing existing results files");
  cmd.add_flag("-q,--quiet", a.quiet, "No progress output");
  add_memory_limit_option(cmd, a.memory_limit);
}

void check_resume_force(const ExperimentArgs& a) {
  if (a.resume && a.force) throw CLI::ValidationError("--resume and --force exclude each other");
}

}  // namespace hublab::cli
