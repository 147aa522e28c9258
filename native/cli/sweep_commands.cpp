// Commands of several experiments, one folder each (resumable like any
// experiment), and the collection's table and report beside them:
// hublab cost-sweep and hublab covid-sensitivity.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cli/commands.h"
#include "cli/experiment_folder.h"
#include "cli/scenario_source.h"
#include "cli/validators.h"
#include "experiment/covid_study.h"
#include "policy/policy_options.h"
#include "report/covid_study_report.h"
#include "report/sweep_report.h"
#include "runner/experiment_run.h"
#include "scenario/scenario_error.h"
#include "scenario/validate.h"

namespace hublab::cli {
namespace {

namespace fs = std::filesystem;

// hublab cost-sweep (Appendix C): one experiment per multiplier of the
// teachers' costs, each in its own folder (resumable like any experiment),
// then the sweep's table, sweep.json and report.html.
// The sweep's policies unless told otherwise.
const std::vector<std::string> kCostSweepPolicies = {"ats", "ats-posterior", "myopic", "naive"};

struct CostSweepArgs {
  ExperimentArgs base;
  std::vector<double> multipliers{0.0, 0.25, 0.5, 1.0, 2.0, 4.0};
};

int cost_sweep(CostSweepArgs a) {
  if (a.multipliers.empty()) throw ScenarioError("--multipliers", "at least one");
  std::vector<double> sorted = a.multipliers;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) throw ScenarioError("--multipliers", "a multiplier is listed twice");
  for (std::size_t i = 0; i < a.multipliers.size(); ++i)  // one folder each
    for (std::size_t j = 0; j < i; ++j)
      if (multiplier_label(a.multipliers[i]) == multiplier_label(a.multipliers[j]))
        throw ScenarioError("--multipliers", format_number(a.multipliers[j]) + " and " + format_number(a.multipliers[i]) + " would share the folder " +
                                                 multiplier_label(a.multipliers[i]) + ": give multipliers that differ in their first 6 digits");
  const Scenario sc = load_scenario(a.base.scenario, limits_from(a.base.memory_limit));
  if (a.base.costs.empty())  // Appendix C: teacher m costs m (1, 2, 3 for the three professors)
    for (int m = 0; m < sc.num_teachers(); ++m) a.base.costs.push_back(m + 1.0);
  if (a.base.policies.empty()) a.base.policies = kCostSweepPolicies;
  const fs::path dir = a.base.out.empty() ? fs::path("results") / (folder_name(sc.name) + "-cost-sweep") : fs::path(a.base.out);
  std::vector<ExperimentConfig> configs;
  for (double m : a.multipliers) {  // every setting is checked before the first runs
    ExperimentArgs e = a.base;
    e.cost_scale = m;
    configs.push_back(experiment_config(e));
    check_experiment(experiment_run(a.base, configs.back(), dir / multiplier_label(m)));
  }
  CostSweep sweep{&sc, a.multipliers, a.base.costs, a.base.policies, a.base.runs, {}};
  for (std::size_t i = 0; i < a.multipliers.size(); ++i) {
    const fs::path folder = dir / multiplier_label(a.multipliers[i]);
    if (!a.base.quiet) std::cerr << "hublab: cost multiplier " << a.multipliers[i] << " -> " << folder.string() << "\n";
    int status = 0;
    auto summary = run_into_folder(a.base, configs[i], folder, status);
    if (!summary) return status;  // interrupted: --resume continues the sweep
    sweep.summaries.push_back(std::move(*summary));
  }
  std::ostringstream md;
  print_sweep_table(md, sweep);
  write_collection(dir, "sweep", sweep_json(sweep), md.str());
  return 0;
}

// hublab covid-sensitivity: section 4.1's trial for every sensitivity source
// and world (core/experiment/covid_study.h), one experiment each in
// <out>/<source>/<world> (resumable like any experiment), then the paper's
// claims checked on each: sensitivity.json, sensitivity.md and report.html.
struct CovidStudyArgs {
  ExperimentArgs base;
  std::vector<std::string> sources, worlds;  // names; empty: all
};

// The entries of `all` named in `names` (every entry when none is), in `all`'s order.
template <typename Entry>
std::vector<const Entry*> pick(const std::vector<Entry>& all, const std::vector<std::string>& names, const std::string& option) {
  std::vector<const Entry*> out;
  std::string known;
  for (const auto& e : all) known += (known.empty() ? "" : ", ") + e.name;
  for (const auto& n : names) {
    bool found = false;
    for (const auto& e : all) found = found || e.name == n;
    if (!found) throw ScenarioError(option, "unknown \"" + n + "\" (known: " + known + ")");
  }
  for (const auto& e : all)
    if (names.empty() || std::find(names.begin(), names.end(), e.name) != names.end()) out.push_back(&e);
  return out;
}

int covid_sensitivity(CovidStudyArgs a) {
  CovidStudy study;
  if (a.base.policies.empty()) a.base.policies = covid_study_policies();
  for (const auto& label : covid_study_ats_labels())
    if (std::find(a.base.policies.begin(), a.base.policies.end(), label) != a.base.policies.end()) study.ats.push_back(label);
  const auto has = [&](const std::string& prefix) {
    return std::any_of(a.base.policies.begin(), a.base.policies.end(), [&](const std::string& p) { return p.rfind(prefix, 0) == 0; });
  };
  if (study.ats.empty() || !has("random-arms") || !has("naive"))
    throw ScenarioError("--policies", "the claims compare ats or ats-posterior with random-arms and a naive baseline: list them");
  study.policies = a.base.policies;
  study.runs = a.base.runs;
  const fs::path dir = a.base.out.empty() ? fs::path("results") / "covid-vaccine-sensitivity" : fs::path(a.base.out);
  std::vector<ExperimentConfig> configs;
  for (const CovidSource* source : pick(covid_sources(), a.sources, "--sources"))
    for (const CovidWorld* world : pick(covid_worlds(), a.worlds, "--worlds")) {  // every cell is checked before the first runs
      study.cells.push_back({source, world, covid_study_scenario(*source, *world), {}});
      validate_scenario(study.cells.back().scenario, limits_from(a.base.memory_limit));
      configs.push_back(experiment_config(a.base, study.cells.back().scenario));
      check_experiment(experiment_run(a.base, configs.back(), dir / source->name / world->name));
    }
  for (std::size_t i = 0; i < study.cells.size(); ++i) {
    auto& c = study.cells[i];
    const fs::path folder = dir / c.source->name / c.world->name;
    if (!a.base.quiet) std::cerr << "hublab: " << c.source->name << ", " << c.world->name << " -> " << folder.string() << "\n";
    int status = 0;
    auto summary = run_into_folder(a.base, configs[i], folder, status);
    if (!summary) return status;  // interrupted: --resume continues the study
    c.summary = std::move(*summary);
  }
  const nlohmann::ordered_json doc = covid_study_json(study);
  std::ostringstream md;
  print_covid_study_table(md, study, doc);
  write_collection(dir, "sensitivity", doc, md.str());
  return 0;
}

}  // namespace

void add_sweep_commands(CLI::App& app, Action& action) {
  static CostSweepArgs c;
  auto* cs = app.add_subcommand("cost-sweep", "Appendix C: the experiment at each multiple of the teachers' costs, one folder each, and their sweep");
  add_run_options(*cs, c.base, "Results folder (default: results/<scenario name>-cost-sweep)");
  cs->add_option("--multipliers", c.multipliers, "Cost multipliers")->capture_default_str()->expected(1, 64)->check(number_in(0.0, kLargestDouble));
  cs->add_option("--costs", c.base.costs, "The teachers' costs before the multiplier (default: 1, 2, ..: teacher m costs m)")->expected(1, 64)->check(number_in(0.0, kLargestDouble));
  std::string policies;
  for (const auto& p : kCostSweepPolicies) policies += (policies.empty() ? "" : " ") + p;
  cs->add_option("-p,--policies", c.base.policies, "Policy specifications (default: " + policies + ")");
  cs->callback([&action] {
    check_resume_force(c.base);
    action = [] { return cost_sweep(c); };
  });

  static CovidStudyArgs v;
  auto* vs = app.add_subcommand("covid-sensitivity",
                                "Section 4.1's vaccine trial for every source of the tests' sensitivities and every world, one folder each, and the paper's claims checked on each");
  add_episode_options(*vs, v.base, "Results folder (default: results/covid-vaccine-sensitivity)");
  std::string source_names, world_names, covid_policies;
  for (const auto& s : covid_sources()) source_names += (source_names.empty() ? "" : ", ") + s.name;
  for (const auto& w : covid_worlds()) world_names += (world_names.empty() ? "" : ", ") + w.name;
  for (const auto& p : covid_study_policies()) covid_policies += (covid_policies.empty() ? "" : " ") + p;
  vs->add_option("--sources", v.sources, "Sensitivity sources (default: all: " + source_names + "; docs/REPRODUCTION.md cites each)")->expected(1, 64);
  vs->add_option("--worlds", v.worlds, "Worlds (default: all: " + world_names + ")")->expected(1, 64);
  vs->add_option("-p,--policies", v.base.policies, "Policy specifications (default: " + covid_policies + ")");
  vs->callback([&action] {
    check_resume_force(v.base);
    action = [] { return covid_sensitivity(v); };
  });

}

}  // namespace hublab::cli
