// hublab list | show SCENARIO | validate FILE...
#include <iostream>
#include <sstream>

#include "api/catalog.h"
#include "cli/commands.h"
#include "cli/validators.h"
#include "cli/scenario_source.h"
#include "registry/policy_registry.h"
#include "scenario/grid.h"
#include "scenario/presets.h"
#include "scenario/scenario_json.h"

namespace hublab::cli {

void add_memory_limit_option(CLI::App& command, double& mebibytes) {
  command.add_option("--memory-limit", mebibytes, "Largest exact belief allowed, in MiB")
      ->capture_default_str()
      ->check(positive_up_to(kMaxMemoryLimitMiB, "MiB"));
}

ValidationLimits limits_from(double mebibytes) {
  ValidationLimits limits;
  limits.memory_bytes = static_cast<std::uint64_t>(mebibytes * 1024.0 * 1024.0);
  return limits;
}

void add_list_commands(CLI::App& app, Action& action) {
  auto* list = app.add_subcommand("list", "List the built-in scenarios and policies");
  list->callback([&action] {
    action = [] {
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
  static double show_limit = 4096;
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
  static double validate_limit = 4096;
  auto* validate = app.add_subcommand("validate", "Check scenario files; exit code 2 on the first invalid one");
  validate->add_option("files", files, "Scenario files or preset names")->required();
  add_memory_limit_option(*validate, validate_limit);
  validate->callback([&action] {
    action = [] {
      for (const auto& f : files) {
        const Scenario sc = load_scenario(f, limits_from(validate_limit));
        std::cout << f << ": ok (" << scenario_facts_text(sc) << ")\n";
      }
      return 0;
    };
  });
}

}  // namespace hublab::cli
