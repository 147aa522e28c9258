// hublab: the native command-line program. See README.md and `hublab --help`.
#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstring>
#include <string>
#include <iostream>

#include "api/version.h"
#include "cli/commands.h"
#include "scenario/scenario_error.h"

namespace {

// An error as printed: whole unless it is longer than a screen, when its start
// and how much was left out (a 5 MB name or a 100 KB policy specification
// quoted in full helps no one).
std::string shortened(const std::string& message) {
  constexpr std::size_t kMax = 1000;
  if (message.size() <= kMax) return message;
  std::size_t cut = kMax;
  while (cut > 0 && (static_cast<unsigned char>(message[cut]) & 0xC0) == 0x80) --cut;  // not inside a UTF-8 character
  return message.substr(0, cut) + "... (" + std::to_string(message.size() - cut) + " more characters)";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hublab: Hidden Utility Bandits and Active Teacher Selection"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("hublab ") + hublab::kVersion);
  hublab::cli::Action action;
  hublab::cli::add_list_commands(app, action);
  hublab::cli::add_run_command(app, action);
  hublab::cli::add_bench_command(app, action);
  hublab::cli::add_experiment_commands(app, action);
  hublab::cli::add_sweep_commands(app, action);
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
    std::cerr << "hublab: error: " << shortened(e.what()) << "\n(run `hublab --help` for usage)\n";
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
    std::cerr << "hublab: error: " << shortened(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "hublab: error: " << shortened(e.what()) << "\n";
    return 1;
  }
}
