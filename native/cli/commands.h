// The hublab subcommands. Each add_* function registers one on the CLI11 app;
// when the user picks it, its callback stores the work to do in `action`,
// which main() runs inside its error handling (exit code 2 for bad input).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

#include "scenario/validate.h"

namespace hublab::cli {

using Action = std::function<int()>;

void add_list_commands(CLI::App& app, Action& action);        // list, show, validate
void add_run_command(CLI::App& app, Action& action);          // run
void add_bench_command(CLI::App& app, Action& action);        // bench
void add_experiment_commands(CLI::App& app, Action& action);  // experiment, merge
void add_sweep_commands(CLI::App& app, Action& action);       // cost-sweep, covid-sensitivity
void add_study_commands(CLI::App& app, Action& action);       // rationality, bounds

// --memory-limit, shared by every command that loads a scenario (MiB); its
// default is the native one (ValidationLimits::kNativeMemoryBytes).
inline constexpr double kDefaultMemoryLimitMiB = static_cast<double>(ValidationLimits::kNativeMemoryBytes) / (1024.0 * 1024.0);
void add_memory_limit_option(CLI::App& command, double& mebibytes);
ValidationLimits limits_from(double mebibytes);

}  // namespace hublab::cli
