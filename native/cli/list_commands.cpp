// hublab list | show SCENARIO | validate FILE...
#include <iostream>
#include <sstream>

#include "api/catalog.h"
#include "cli/commands.h"
#include "cli/validators.h"
#include "cli/scenario_source.h"
#include "experiment/run_memory.h"
#include "experiment/series.h"
#include "experiment/step_time.h"
#include "registry/policy_registry.h"
#include "scenario/grid.h"
#include "scenario/presets.h"
#include "scenario/scenario_json.h"

namespace hublab::cli {
namespace {

// Each policy's time per step by the cost model, and what a trace adds.
void print_step_times(const Scenario& sc, const std::vector<const PolicyFactory*>& policies) {
  const StepTimes times = estimate_step_times(sc, policies);
  std::cout << "  time per step (cost model, on the reference machine of docs/PERFORMANCE.md; "
            << (times.trace_refused ? "a trace is refused: too many arms" : "a trace adds up to " + human_seconds(times.trace_seconds)) << "):\n";
  for (const auto& p : times.policies) {
    std::cout << "    " << p.label << ": ";
    if (!p.unmodelled.empty())
      std::cout << "no estimate (" << p.unmodelled << " is beyond the cost model)\n";
    else
      std::cout << "about " << human_seconds(p.seconds) << (p.budget ? " (its time budget stops it)" : "") << "\n";
  }
}

}  // namespace

void add_memory_limit_option(CLI::App& command, double& mebibytes) {
  command.add_option("--memory-limit", mebibytes, "Largest memory a run may take (its estimate: hublab validate -p), in MiB")
      ->capture_default_str()
      ->check(positive_up_to(ValidationLimits::kMaxMemoryMiB, "MiB"));
}

ValidationLimits limits_from(double mebibytes) {
  ValidationLimits limits;
  limits.memory_bytes = static_cast<std::uint64_t>(mebibytes * 1024.0 * 1024.0);
  return limits;
}

void add_list_commands(CLI::App& app, Action& action) {
  static bool list_json = false;
  auto* list = app.add_subcommand("list", "List the built-in scenarios and policies");
  list->add_flag("--json", list_json,
                 "Print the catalog as JSON instead: presets, policies with their option schemas, suites and series (what the wasm module reports)");
  list->callback([&action] {
    action = [] {
      if (list_json) {
        const Scenario fruit = load_preset("fruit");  // option schemas and suites are described against it, as list_policies() does
        std::cout << nlohmann::ordered_json{{"presets", presets_json()}, {"policies", policies_json(fruit)},
                                            {"suites", suites_json(fruit)}, {"series", series_json()}}
                         .dump(1)
                  << "\n";
        return 0;
      }
      std::cout << "scenarios (presets):\n";
      for (const auto& p : list_presets()) std::cout << "  " << p.name << "\n      " << p.summary << "\n";
      std::cout << "policies (NAME or NAME:key=value,...):\n";
      for (const auto& p : list_policies()) {
        std::cout << "  " << p.name << "\n      " << p.summary << "\n";
        const std::string help = options_help(p);
        if (help.empty()) continue;
        std::cout << "      options:\n";
        std::istringstream lines(help);
        for (std::string line; std::getline(lines, line);) std::cout << "        " << line << "\n";
      }
      return 0;
    };
  });

  static std::string show_name;
  static double show_limit = kDefaultMemoryLimitMiB;
  auto* show = app.add_subcommand("show", "Print a scenario as JSON, every field explicit");
  show->add_option("scenario", show_name, "Preset name or scenario file")->required();
  add_memory_limit_option(*show, show_limit);
  show->callback([&action] {
    action = [] {
      std::cout << scenario_to_json(load_scenario(show_name, limits_from(show_limit))).dump(2) << "\n";
      return 0;
    };
  });

  static std::vector<std::string> files;
  static double validate_limit = kDefaultMemoryLimitMiB;
  static std::vector<std::string> validate_policies;
  static int validate_steps = 0;
  static int validate_jobs = 1;
  auto* validate = app.add_subcommand("validate", "Check scenario files; exit code 2 on the first invalid one");
  validate->add_option("files", files, "Scenario files or preset names")->required();
  add_memory_limit_option(*validate, validate_limit);
  validate->add_option("-p,--policy", validate_policies, "Also check these policies and print the memory a run of them needs");
  validate->add_option("-n,--steps", validate_steps, "Steps of that run (default: the scenario's)")->transform(integer_in(1, ValidationLimits::kMaxSteps));
  validate->add_option("-j,--jobs", validate_jobs, "Episodes at once in that run")->capture_default_str()->transform(integer_in(1, 4096));
  validate->callback([&action] {
    action = [] {
      for (const auto& f : files) {
        const Scenario sc = load_scenario(f, limits_from(validate_limit));
        std::cout << f << ": ok (" << scenario_facts_text(sc) << ")\n";
        if (validate_policies.empty()) continue;
        std::vector<PolicyFactory> factories;
        for (const auto& p : validate_policies) factories.emplace_back(parse_policy_spec(p), sc);
        std::vector<const PolicyFactory*> policies;
        for (const auto& p : factories) policies.push_back(&p);
        const int steps = validate_steps > 0 ? validate_steps : sc.steps;
        check_run_memory(sc, policies, steps, validate_jobs, 0, limits_from(validate_limit));
        // Bytes as an integer too, for scripts (tests/native/memory_estimate_test.sh compares them with peak RSS).
        const double bytes = run_memory_bytes(sc, policies, steps, validate_jobs);
        std::cout << "  memory: about " << human_bytes(bytes) << " (" << static_cast<std::uint64_t>(bytes) << " bytes) for " << steps
                  << " steps, " << validate_jobs << " episode(s) at once\n";
        // A trace (hublab run, a session, the web page) also keeps the grid's sorted values.
        const double traced = run_memory_bytes(sc, policies, steps, 1, 0, SeriesLayout::memory_bytes(grid_counts(sc)));
        std::cout << "  traced: about " << human_bytes(traced) << " (" << static_cast<std::uint64_t>(traced)
                  << " bytes) for one episode with a trace (hublab run)\n";
        print_step_times(sc, policies);
      }
      return 0;
    };
  });
}

}  // namespace hublab::cli
