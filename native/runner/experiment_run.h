// One experiment from its configuration to its records and summary, in
// memory: what `hublab experiment`, `hublab cost-sweep` and `hublab merge`
// call (the commands only turn options into a configuration and print).
//
// run_experiment checks everything before it writes anything (the results
// file's configuration and shard when resuming, every record read back, the
// memory estimate of the jobs at once), then runs the episodes of its shard
// that are not in the results file yet on `jobs` threads, appending each
// record as it finishes, with progress on stderr. An interrupted run loses
// nothing: --resume continues it.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "experiment/plan.h"
#include "runner/results_lock.h"
#include "experiment/summary.h"
#include "scenario/validate.h"

namespace hublab::cli {

struct ExperimentRun {
  ExperimentConfig config;
  std::filesystem::path results;  // the results file (JSON lines), created with its folder
  Shard shard;
  bool resume = false;  // continue `results`, which must hold this configuration and shard
  bool force = false;   // replace `results` if it exists (else an existing file is an error)
  int jobs = 0;         // threads; 0: every core
  bool quiet = false;   // no progress output
  ValidationLimits limits;
};

struct ExperimentOutcome {
  std::vector<EpisodeRecord> records;  // every record of the shard: those resumed and those run
  std::size_t in_shard = 0;            // the shard's episodes
  int interrupted = 0;                 // the signal that stopped the run (records hold what finished), or 0
  std::shared_ptr<ResultsLock> lock;   // the results file's, held while the outcome lives (its summary is written under it)
};

// Throws ScenarioError (exit 2) for what run_experiment would refuse before
// running an episode: a policy listed twice, a run too large for the memory
// limit (sized as if none of the shard's episodes were done). For commands
// that run several experiments, so that each is checked before the first runs.
void check_experiment(const ExperimentRun& run);

// Throws ScenarioError (exit 2) for bad input, before anything is written.
ExperimentOutcome run_experiment(const ExperimentRun& run);

// The summary of a whole experiment's records (in any order).
ExperimentSummary summarize_experiment(const ExperimentConfig& config, std::vector<EpisodeRecord> records);

// Shards joined: every results file of `inputs` (files, or folders holding
// episodes*.jsonl) checked to be of one experiment, with no episode missing,
// none outside the plan and no two different records of one episode; the
// merged file written to `merged` (replaced only with `force`).
struct MergedResults {
  ExperimentConfig config;
  std::vector<EpisodeRecord> records;  // in plan order
  std::size_t files = 0;
  std::shared_ptr<ResultsLock> lock;  // the merged file's, held while the result lives
};
MergedResults merge_results(const std::vector<std::string>& inputs, const std::filesystem::path& merged, bool force);

}  // namespace hublab::cli
