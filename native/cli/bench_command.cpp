// hublab bench SCENARIO -p POLICY: how fast one episode's decisions are, as
// the same workload the wasm module's benchmark (scripts/bench-wasm.mjs) runs,
// so the two can be compared in one run. It steps an EpisodeSession, as the
// module does: the per-step belief summary and insight are timed too, on both
// sides alike. Prints one JSON line.
#include <iostream>
#include <nlohmann/json.hpp>

#include "api/episode_session.h"
#include "cli/commands.h"
#include "cli/validators.h"
#include "cli/episode_request.h"
#include "runner/parallel_episodes.h"
#include "runner/thread_parallel_for.h"

namespace hublab::cli {
namespace {

struct BenchArgs {
  EpisodeArgs episode{"paper-recommendation", "ats-posterior", "1217", 1, 0, 200};  // -n: the timed steps
  int warmup = 5;
  int jobs = 0;  // 0: all cores
};

int bench(const BenchArgs& a) {
  const int steps = a.episode.steps;
  EpisodeRequest request = episode_request(a.episode);
  request.steps = a.warmup + steps;
  EpisodeSession session(request);
  session.set_parallel(thread_parallel_for(a.jobs > 0 ? a.jobs : machine_threads()));
  session.advance(a.warmup);  // first-time allocations and tables, as in the wasm run
  const double start = steady_seconds();
  session.advance(steps);
  const double seconds = steady_seconds() - start;
  long long queries = 0;
  for (int q : session.integer_series("tree_queries", a.warmup + 1, a.warmup + steps + 1)) queries += q;
  std::cout << nlohmann::json{{"policy", a.episode.policy}, {"steps", steps}, {"seconds", seconds}, {"tree_queries", queries},
                              {"queries_per_second", seconds > 0 ? static_cast<double>(queries) / seconds : 0.0},
                              {"steps_per_second", seconds > 0 ? steps / seconds : 0.0}}
                   .dump()
            << "\n";
  return 0;
}

}  // namespace

void add_bench_command(CLI::App& app, Action& action) {
  static BenchArgs a;
  auto* cmd = app.add_subcommand("bench", "Time the decisions of one episode (tree queries/s); the wasm benchmark runs the same");
  add_episode_options(*cmd, a.episode, false, false, "Timed steps");
  cmd->add_option("--warmup", a.warmup, "Untimed steps first")->capture_default_str()->transform(integer_in(0, 1'000'000));
  add_summary_jobs_option(*cmd, a.jobs);
  cmd->callback([&action] { action = [] { return bench(a); }; });
}

}  // namespace hublab::cli
