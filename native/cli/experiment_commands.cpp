// hublab experiment SCENARIO: tasks x runs x policies on all cores, resumable
// and shardable (--suite unknown-teachers: the study of four such experiments);
// hublab merge: joins shards and summarises.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cli/commands.h"
#include "cli/experiment_folder.h"
#include "cli/scenario_source.h"
#include "cli/validators.h"
#include "experiment/suites.h"
#include "report/teacher_study.h"
#include "runner/experiment_run.h"
#include "scenario/scenario_error.h"

namespace hublab::cli {
namespace {

namespace fs = std::filesystem;

// The unknown-teachers study (--suite unknown-teachers): the experiment with
// the betas known and hidden, the questions drawn and chosen, one folder per
// variant (each resumable like any experiment) on the same tasks and seeds,
// then study.json, study.md and report.html.
int teacher_study(const ExperimentArgs& a) {
  const Scenario base = load_scenario(a.scenario, limits_from(a.memory_limit));
  const Scenario known = with_known_betas(base, {});
  std::vector<double> candidates = a.hidden_betas;
  if (candidates.empty()) {  // the scenario's own candidates when it hides the betas, else the true betas
    for (const auto& t : base.teachers) candidates.insert(candidates.end(), t.beta_candidates.begin(), t.beta_candidates.end());
    if (candidates.empty())
      for (const auto& t : base.teachers) candidates.push_back(t.beta);
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    if (candidates.size() < 2) throw ScenarioError("--hide-betas", "every teacher has the same beta: give the candidates to hide it among");
  }
  // Distinct betas when asked or when the scenario's own prior says so (its known variants drop the rule).
  const bool distinct = a.distinct_betas || base.prior.betas == BetaProfiles::Distinct;
  const fs::path dir = a.out.empty() ? fs::path("results") / (folder_name(known.name) + "-unknown-teachers" + (distinct ? "-distinct" : ""))
                                     : fs::path(a.out);
  TeacherStudy study{&known, candidates, {}, a.runs, teacher_study_variants()};
  std::vector<ExperimentConfig> configs;
  for (const auto& v : study.variants) {  // every variant is checked before the first runs
    ExperimentArgs e = a;
    e.hidden_betas = v.hidden ? candidates : std::vector<double>{};
    e.distinct_betas = v.hidden && distinct;  // the known variants have nothing hidden to relate
    e.choose_questions = v.chosen;
    try {  // said with the variant's name
      configs.push_back(experiment_config(e, known));
      check_experiment(experiment_run(a, configs.back(), dir / v.name));
    } catch (const ScenarioError& err) {
      throw ScenarioError(err.field(), "the " + v.name + " variant: " + err.reason());
    }
  }
  study.policies = configs.front().policies;
  if (std::find(study.policies.begin(), study.policies.end(), study.reference) == study.policies.end()) study.reference = study.policies.front();
  for (std::size_t i = 0; i < study.variants.size(); ++i) {
    const fs::path folder = dir / study.variants[i].name;
    if (!a.quiet) std::cerr << "hublab: " << study.variants[i].name << " -> " << folder.string() << "\n";
    int status = 0;
    auto summary = run_into_folder(a, configs[i], folder, status);
    if (!summary) return status;  // interrupted (--resume continues the study), or a shard
    study.variants[i].summary = std::move(*summary);
  }
  std::ostringstream md;
  print_teacher_study_table(md, study);
  write_collection(dir, "study", teacher_study_json(study), md.str());
  return 0;
}

int experiment(const ExperimentArgs& a) {
  if (a.suite == "unknown-teachers") {
    if (a.shard != "1/1") throw ScenarioError("--shard", "the unknown-teachers study runs whole: shard its variants as experiments");
    if (a.choose_questions) throw ScenarioError("--choose-questions", "the unknown-teachers study runs questions drawn and chosen both");
    return teacher_study(a);
  }
  const ExperimentConfig cfg = experiment_config(a);  // everything is checked before anything is written
  const fs::path dir = a.out.empty() ? fs::path("results") / folder_name(cfg.scenario.name) : fs::path(a.out);
  int status = 0;
  run_into_folder(a, cfg, dir, status);
  return status;
}

struct MergeArgs {
  std::vector<std::string> inputs;
  std::string out;
  bool force = false;
};

int merge(const MergeArgs& a) {
  const fs::path dir(a.out);
  MergedResults merged = merge_results(a.inputs, dir / "episodes.jsonl", a.force);  // holds the merged file's lock
  std::cerr << "hublab: merged " << merged.files << " files, " << merged.records.size() << " episodes into " << (dir / "episodes.jsonl").string() << "\n";
  write_summary(merged.config, summarize_experiment(merged.config, std::move(merged.records)), dir);
  return 0;
}

}  // namespace

void add_experiment_commands(CLI::App& app, Action& action) {
  static ExperimentArgs a;
  auto* cmd = app.add_subcommand("experiment", "Run tasks x runs x policies on all cores, resumably, and summarise");
  add_run_options(*cmd, a, "Results folder (default: results/<scenario name>)");
  cmd->add_option("-p,--policies", a.policies, "Policy specifications (default: those of --suite)");
  std::string suites = "Named policy list:";
  std::vector<std::string> names;
  for (const auto& suite : list_suites()) {
    suites += (names.empty() ? " " : ", ") + suite.name + " (" + suite.summary + ")";
    names.push_back(suite.name);
  }
  cmd->add_option("--suite", a.suite, suites)->capture_default_str()->check(CLI::IsMember(names));
  cmd->add_option("--hide-betas", a.hidden_betas,
                  "Hide every teacher's beta among these candidates (uniform prior; each true beta must be one): the agents "
                  "learn who is an expert. Results go to results/<scenario>-hidden-betas")
      ->expected(2, 64)
      ->check(number_in(0.0, kLargestDouble));
  cmd->add_flag("--distinct-betas", a.distinct_betas,
                "With hidden betas: no two teachers share one (prior.betas \"distinct\"; four teachers among four candidates: "
                "one of each, nobody says who). Results go to results/<scenario>-distinct");
  cmd->add_flag("--choose-questions", a.choose_questions,
                "The agent chooses each query's pair among the query profile's (query_choice \"agent\")");
  cmd->add_option("--shard", a.shard, "Run only part i of n (1-based) of the episodes")->capture_default_str();
  cmd->callback([&action] {
    check_resume_force(a);
    action = [] { return experiment(a); };
  });

  static MergeArgs m;
  auto* mc = app.add_subcommand("merge", "Join the shards of an experiment and summarise them");
  mc->add_option("inputs", m.inputs, "Results files or folders holding episodes*.jsonl")->required();
  mc->add_option("-o,--out", m.out, "Folder for the merged episodes.jsonl and summary.json")->required();
  mc->add_flag("--force", m.force, "Replace an existing merged file");
  mc->callback([&action] { action = [] { return merge(m); }; });
}

}  // namespace hublab::cli
