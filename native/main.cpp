// hublab: the native command-line program. See README.md and `hublab --help`.
#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstring>
#include <iostream>

#include "api/version.h"
#include "cli/commands.h"
#include "scenario/scenario_error.h"

int main(int argc, char** argv) {
  CLI::App app{"hublab: Hidden Utility Bandits and Active Teacher Selection"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("hublab ") + hublab::kVersion);
  hublab::cli::Action action;
  hublab::cli::add_list_commands(app, action);
  hublab::cli::add_run_command(app, action);
  hublab::cli::add_bench_command(app, action);
  hublab::cli::add_experiment_commands(app, action);
  hublab::cli::add_study_commands(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "hublab: error: " << e.what() << "\n(run `hublab --help` for usage)\n";
    return 2;
  }
  try {
    const int status = action ? action() : 0;
    // A full disk or a closed pipe must not pass for success: what went to
    // standard output is the command's result.
    std::cout.flush();
    if (!std::cout) {
      std::cerr << "hublab: error: writing standard output failed: " << std::strerror(errno) << "\n";
      return 1;
    }
    return status;
  } catch (const hublab::ScenarioError& e) {
    std::cerr << "hublab: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "hublab: error: " << e.what() << "\n";
    return 1;
  }
}
