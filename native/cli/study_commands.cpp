// hublab rationality: the paper's teacher-rationality experiment (section 4.2)
// and the comparison with the rationality posterior, optionally over a sweep
// of beta pairs and episode lengths. Prints a table and writes summary.json
// and table.md into a results folder (whole files or nothing).
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "api/version.h"
#include "cli/commands.h"
#include "cli/output_file.h"
#include "cli/validators.h"
#include "experiment/rationality_study.h"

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
  nlohmann::ordered_json doc{{"experiment", "teacher rationality (paper section 4.2)"}, {"hublab_version", kVersion}, {"settings", nlohmann::ordered_json::array()}};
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
  std::cout << table.str() << "\nThe paper reports MSE 0.061 (the authors' notebook: 0.0616) for betas 0.01, 1 over 100 runs of 1000 steps.\n"
            << "summary: " << (fs::path(a.out) / "summary.json").string() << ", table: " << (fs::path(a.out) / "table.md").string() << "\n";
  return 0;
}

}  // namespace

void add_study_commands(CLI::App& app, Action& action) {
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
