// What every command that runs experiments shares: their options, the
// experiment they describe, and running one into its folder (resumable,
// shardable) with its summary, table and report written there.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "experiment/summary.h"
#include "runner/experiment_run.h"
#include "scenario/scenario.h"

namespace hublab::cli {

inline constexpr double kLargestDouble = std::numeric_limits<double>::max();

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
  // No two teachers share a beta (scenario option prior.betas "distinct"); needs hidden betas.
  bool distinct_betas = false;
  // The agent chooses each query's pair (scenario option query_choice "agent").
  bool choose_questions = false;
};

// The default results folder's name for a scenario name: letters, digits,
// '.', '_' and '-' only, no leading dot, never empty, so that the folder is
// always a child of results/ ("../../x" becomes "x", "/tmp/y" "tmp-y"); a name
// longer than 80 characters keeps its start and gets a hash of the whole (a
// file name may have 255 bytes, and two long names that share a start must
// not share a folder).
std::string folder_name(const std::string& name);

// Writes summary.json, table.md and report.html (the figures, self-contained) and prints the table.
void write_summary(const ExperimentConfig& cfg, const ExperimentSummary& summary, const std::filesystem::path& dir);

// What a command of several experiments writes beside their folders, and prints: <stem>.json
// (the data report.html draws), <stem>.md (its table) and report.html.
void write_collection(const std::filesystem::path& dir, const std::string& stem, const nlohmann::ordered_json& doc, const std::string& markdown);

// The experiment the options describe: the scenario (loaded from a.scenario,
// or the one given) with its costs and hidden betas, the tasks, the policies.
ExperimentConfig experiment_config(const ExperimentArgs& a, Scenario scenario);
ExperimentConfig experiment_config(const ExperimentArgs& a);

// The run of `cfg` into `dir` the options describe (its shard's results file, resume, jobs, ...).
ExperimentRun experiment_run(const ExperimentArgs& a, const ExperimentConfig& cfg, const std::filesystem::path& dir);

// Runs the experiment into its folder and writes its summary there (under the
// results file's lock) once every episode is done; returns it (nullopt for a
// shard, or when interrupted: then `status` is the exit status).
std::optional<ExperimentSummary> run_into_folder(const ExperimentArgs& a, const ExperimentConfig& cfg, const std::filesystem::path& dir, int& status);

// The options of every command that runs experiments: the scenario and its
// tasks (add_run_options) and the rest (add_episode_options).
void add_run_options(CLI::App& cmd, ExperimentArgs& a, const std::string& out_help);
void add_episode_options(CLI::App& cmd, ExperimentArgs& a, const std::string& out_help);
// --resume and --force exclude each other.
void check_resume_force(const ExperimentArgs& a);

}  // namespace hublab::cli
