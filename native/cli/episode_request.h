// The episode a command names with its arguments (run, bench): the scenario
// (a preset or a file), task, policy, seed, run, steps and memory limit, as
// the core's EpisodeRequest, errors naming the options.
#pragma once

#include <cstdint>
#include <string>

#include "cli/commands.h"
#include "experiment/open_episode.h"

namespace hublab::cli {

struct EpisodeArgs {
  std::string scenario;
  std::string policy = "random";
  std::string task;
  std::uint64_t seed = 1;
  int run = 0;
  int steps = 0;  // 0: the scenario's
  double memory_limit = kDefaultMemoryLimitMiB;
};

EpisodeRequest episode_request(const EpisodeArgs& args);

// The options that fill `args` on `command`: the scenario (a positional
// argument, required or not), -p, -t, -s, --run (with `with_run`), -n (its
// help `steps_help`) and --memory-limit.
void add_episode_options(CLI::App& command, EpisodeArgs& args, bool scenario_required, bool with_run, const std::string& steps_help);

// -j: the threads each step's belief summary may use (0, the default: all cores). The numbers do not depend on it.
void add_summary_jobs_option(CLI::App& command, int& jobs);

}  // namespace hublab::cli
