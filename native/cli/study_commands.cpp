// The paper's side studies as commands.
// hublab rationality: the teacher-rationality experiment (section 4.2) and the
// comparison with the rationality posterior, optionally over a sweep of beta
// pairs and episode lengths. Prints a table and writes summary.json and
// table.md into a results folder (whole files or nothing).
// hublab bounds SCENARIO: Theorems 3.2 and 3.3 for the scenario's teachers,
// as printed and corrected, beside the exact and simulated quantiles.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "api/version.h"
#include "cli/commands.h"
#include "cli/output_file.h"
#include "cli/scenario_source.h"
#include "cli/validators.h"
#include "estimation/query_bounds.h"
#include "experiment/rationality_study.h"
#include "report/report_html.h"

namespace hublab::cli {
namespace {

namespace fs = std::filesystem;

struct RationalityArgs {
  std::vector<double> betas{0.01, 1.0};
  int steps = 1000;
  int runs = 100;
  std::uint64_t seed = 1;
  bool sweep = false;
  std::string out = "results/rationality";
  bool quiet = false;
};

std::string mean_se(const MeanAndError& m) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(4) << m.mean << " +- " << m.se;
  return s.str();
}

std::string list(const std::vector<double>& v) {
  std::ostringstream s;
  for (std::size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
  return s.str();
}

std::string tied_split(const RationalityStudyResult& r) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << r.paper_scaled_tied_pair.mean << " (" << r.paper_scaled_tied_pair.n << " runs) / "
    << r.paper_scaled_untied_pair.mean << " (" << r.paper_scaled_untied_pair.n << ")";
  return s.str();
}

int rationality(const RationalityArgs& a) {
  std::vector<RationalityStudySettings> settings;
  const auto add = [&](std::vector<double> betas, int steps) {
    RationalityStudySettings s;
    s.betas = std::move(betas);
    s.steps = steps;
    s.runs = a.runs;
    s.seed = a.seed;
    settings.push_back(s);
  };
  add(a.betas, a.steps);  // the paper's setting unless told otherwise
  if (a.sweep)
    for (const auto& betas : std::vector<std::vector<double>>{{0.01, 1.0}, {0.1, 1.0}, {0.5, 2.0}, {1.0, 5.0}, {0.0, 0.5, 2.0}})
      for (int steps : {100, 300, 1000})
        if (!(betas == a.betas && steps == a.steps)) add(betas, steps);
  nlohmann::ordered_json doc{{"kind", "rationality"}, {"experiment", "teacher rationality (paper section 4.2)"}, {"hublab_version", kVersion},
                             {"settings", nlohmann::ordered_json::array()}};
  std::ostringstream table;
  table << "| betas | steps | runs | answers per run | paper's estimator: MSE, scaled | (its pair tied in truth / not) | posterior means: MSE, scaled (same runs) | posterior means: MSE, absolute | runs without a paper estimate |\n"
        << "|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < settings.size(); ++k) {
    if (!a.quiet) std::cerr << "setting " << k + 1 << "/" << settings.size() << ": betas " << list(settings[k].betas) << ", " << settings[k].steps << " steps\n";
    const RationalityStudyResult r = run_rationality_study(settings[k]);
    doc["settings"].push_back(rationality_study_to_json(r));
    std::string undefined = std::to_string(r.paper_undefined);
    for (const auto& [why, n] : r.undefined_reasons) undefined += " (" + std::to_string(n) + " " + why + ")";
    table << "| " << list(r.settings.betas) << " | " << r.settings.steps << " | " << r.settings.runs << " | " << std::fixed << std::setprecision(1)
          << r.mean_queries << " | " << mean_se(r.paper_scaled) << " | " << tied_split(r) << " | " << mean_se(r.posterior_scaled) << " | " << mean_se(r.posterior_absolute) << " | "
          << undefined << " |\n";
  }
  fs::create_directories(a.out);
  write_file_atomically((fs::path(a.out) / "summary.json").string(), doc.dump(1) + "\n");
  write_file_atomically((fs::path(a.out) / "table.md").string(), table.str());
  write_file_atomically((fs::path(a.out) / "report.html").string(), report_html(nlohmann::json::parse(doc.dump())));
  std::cout << table.str() << "\nThe paper reports MSE 0.061 (the authors' notebook: 0.0616) for betas 0.01, 1 over 100 runs of 1000 steps.\n"
            << "summary: " << (fs::path(a.out) / "summary.json").string() << ", table: " << (fs::path(a.out) / "table.md").string()
            << ", report: " << (fs::path(a.out) / "report.html").string() << "\n";
  return 0;
}

struct BoundsArgs {
  std::string scenario;
  double confidence = 0.95;
  int r = 0;  // 0: one correct answer per unordered pair
  int trials = 100000;
  std::uint64_t seed = 1;
  double memory_limit = kDefaultMemoryLimitMiB;
};

int bounds(const BoundsArgs& a) {
  const Scenario sc = load_scenario(a.scenario, limits_from(a.memory_limit));
  const int pairs = sc.num_items() * (sc.num_items() - 1) / 2;
  const int r = a.r > 0 ? a.r : pairs;
  Rng rng(a.seed);
  std::cout << "scenario " << sc.name << ": " << sc.num_items() << " items (" << pairs << " pairs), confidence " << a.confidence << ", r = " << r
            << (a.r > 0 ? "" : " (one correct answer per pair)") << ", " << a.trials << " simulated trials per quantile\n\n"
            << "| teacher | beta | worst accuracy p | Thm 3.2 as printed | corrected upper | exact quantile (r) | simulated (r) | Thm 3.3 as printed | corrected lower | exact quantile (pairs) | simulated (pairs) |\n"
            << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (int m = 0; m < sc.num_teachers(); ++m) {
    const double p = worst_accuracy(sc, m);
    std::cout << std::setprecision(4) << "| " << sc.teachers[static_cast<std::size_t>(m)].name << " | " << sc.teachers[static_cast<std::size_t>(m)].beta << " | "
              << p << " | " << paper_upper_bound(r, p, a.confidence) << " | " << markov_upper_bound(r, p, a.confidence) << " | "
              << negative_binomial_quantile(r, p, a.confidence) << " | " << simulated_quantile(r, p, a.confidence, a.trials, rng) << " | "
              << paper_lower_bound(sc.num_items(), p, a.confidence) << " | " << markov_lower_bound(pairs, p, a.confidence) << " | "
              << negative_binomial_quantile(pairs, p, a.confidence) << " | " << simulated_quantile(pairs, p, a.confidence, a.trials, rng) << " |\n";
  }
  std::cout << "\nAn upper bound must be at least the quantile beside it, a lower bound at most. Theorem 3.2 as printed,\n"
               "r (1 - p) / (p kappa), falls as the confidence rises and is below the quantile; Theorem 3.3 as printed is\n"
               "negative once the confidence exceeds p. Corrected (Markov's inequality used the right way round):\n"
               "upper r + r (1 - p) / (p (1 - kappa)), lower kappa n / p for n pairs (docs/REPRODUCTION.md).\n";
  return 0;
}

}  // namespace

void add_study_commands(CLI::App& app, Action& action) {
  static BoundsArgs b;
  auto* bcmd = app.add_subcommand("bounds", "Theorems 3.2 and 3.3 (query complexity) for a scenario, beside exact and simulated quantiles");
  bcmd->add_option("scenario", b.scenario, "Preset name or scenario file")->required();
  bcmd->add_option("-k,--confidence", b.confidence, "Confidence kappa, in (0, 1)")->capture_default_str()->check(CLI::Range(1e-9, 1.0 - 1e-9));
  bcmd->add_option("-r,--correct", b.r, "Correct answers needed (Theorem 3.2's r; default: one per pair)")->check(CLI::Range(1, 1'000'000));
  bcmd->add_option("--trials", b.trials, "Simulated trials per quantile")->capture_default_str()->check(CLI::Range(1, 10'000'000));
  bcmd->add_option("-s,--seed", b.seed, "Seed of the simulation")->capture_default_str()->check(seed_up_to(~std::uint64_t(0)));
  add_memory_limit_option(*bcmd, b.memory_limit);
  bcmd->callback([&action] { action = [] { return bounds(b); }; });

  static RationalityArgs a;
  auto* cmd = app.add_subcommand("rationality", "The paper's teacher-rationality estimation (section 4.2) against the rationality posterior");
  cmd->add_option("--betas", a.betas, "The teachers' true betas (the largest must be above 0)")->capture_default_str()->expected(1, 16)
      ->check(CLI::Range(0.0, 1e6));
  cmd->add_option("-n,--steps", a.steps, "Steps per run")->capture_default_str()->check(CLI::Range(1, 10'000'000));
  cmd->add_option("-r,--runs", a.runs, "Runs (episodes) per setting")->capture_default_str()->check(CLI::Range(1, 1'000'000));
  cmd->add_option("-s,--seed", a.seed, "Master seed")->capture_default_str()->check(seed_up_to(~std::uint64_t(0)));
  cmd->add_flag("--sweep", a.sweep, "Also run beta pairs 0.01/1, 0.1/1, 0.5/2, 1/5 and 0/0.5/2 at 100, 300 and 1000 steps");
  cmd->add_option("-o,--out", a.out, "Results folder")->capture_default_str();
  cmd->add_flag("-q,--quiet", a.quiet, "No progress output");
  cmd->callback([&action] { action = [] { return rationality(a); }; });
}

}  // namespace hublab::cli
