// hublab's benchmarks (Google Benchmark). Run: build/native/native/hublab_bench
// Figures and the machine they came from are kept in docs/PERFORMANCE.md.
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <cstdio>
#include <memory>
#include <string>

#include "belief/product_belief.h"
#include "belief/value_order.h"
#include "experiment/episode.h"
#include "experiment/step_time.h"
#include "model/environment.h"
#include "planner/leaf_estimators.h"
#include "planner/pomcpow.h"
#include "planner/tiger_pomdp.h"
#include "scenario/presets.h"
#include "scenario/scenario_json.h"
#include "scenario/task_select.h"

namespace {

using namespace hublab;

// 6 items at 5 levels, 8 arms at resolution 4: about 10^21 joint states.
Scenario large_scenario() {
  return parse_scenario(R"({
    "items": ["i1","i2","i3","i4","i5","i6"], "arms": ["a1","a2","a3","a4","a5","a6","a7","a8"],
    "teachers": [{"beta": 0.5}, {"beta": 4}],
    "grid": {"utility_levels": [0, 1, 2, 3, 4], "arm_resolution": 4}
  })");
}

// Belief updates with the observations of a random policy in a fixed world.
void belief_updates(benchmark::State& state, const Scenario& sc) {
  const HubModel m(sc, Selection::Specific);
  Rng rng(1);
  const HubState truth = ProductBelief(m).sample(rng);
  std::vector<std::pair<int, Observation>> steps;
  for (int t = 0; t < 4096; ++t) {
    const int a = static_cast<int>(rng.below(static_cast<std::uint64_t>(m.num_actions())));
    steps.emplace_back(a, m.sample_observation(truth, a, rng));
  }
  ProductBelief b(m);
  std::size_t i = 0;
  for (auto _ : state) {
    if (i == steps.size()) {
      state.PauseTiming();
      b = ProductBelief(m);
      i = 0;
      state.ResumeTiming();
    }
    b.update(steps[i].first, steps[i].second);
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_BeliefUpdatePaper(benchmark::State& state) { belief_updates(state, load_preset("paper-recommendation")); }
void BM_BeliefUpdateLargeGrid(benchmark::State& state) { belief_updates(state, large_scenario()); }

// One exact best-arm probabilities on the large grid (what every row of a
// trace computes), after 30 random steps in a fixed world: arg 0 sorts each
// utility vector's values on the way, arg 1 sweeps a ValueOrder kept (the
// trace's way; built once, outside the timing).
void BM_BestArmProbabilitiesLargeGrid(benchmark::State& state) {
  const Scenario sc = large_scenario();
  const HubModel m(sc, Selection::Specific);
  Rng rng(1);
  ProductBelief b(m);
  const HubState truth = b.sample(rng);
  for (int t = 0; t < 30; ++t) {
    const int a = static_cast<int>(rng.below(static_cast<std::uint64_t>(m.num_actions())));
    b.update(a, m.sample_observation(truth, a, rng));
  }
  const std::unique_ptr<const ValueOrder> order = state.range(0) ? std::make_unique<const ValueOrder>(m.grid()) : nullptr;
  for (auto _ : state) benchmark::DoNotOptimize(b.best_arm_probabilities(order.get()));
}

// Whole 1000-step episodes of a baseline on paper task 1217, belief included.
void episodes(benchmark::State& state, const char* policy) {
  const Scenario sc = load_preset("paper-recommendation");
  const auto m = std::make_shared<const HubModel>(sc, Selection::Specific);
  const PolicyFactory f(parse_policy_spec(policy), sc);
  int run = 0;
  for (auto _ : state) benchmark::DoNotOptimize(run_episode(f, m, sc.tasks[0], 1, run++, 1000));
  state.SetItemsProcessed(state.iterations());
}

void BM_EpisodeRandom(benchmark::State& s) { episodes(s, "random"); }
void BM_EpisodeRandomArms(benchmark::State& s) { episodes(s, "random-arms"); }
void BM_EpisodeNaive50(benchmark::State& s) { episodes(s, "naive:T=50,teacher=2"); }
void BM_EpisodeOracle(benchmark::State& s) { episodes(s, "oracle"); }

// One ATS decision (a full search) on paper task 1217: at the start (the
// prior) and after 100 steps of random play. Items are tree queries.
void ats_search(benchmark::State& state, const char* spec, int warmup_steps) {
  const Scenario sc = load_preset("paper-recommendation");
  const PolicyFactory f(parse_policy_spec(spec), sc);
  const HubModel m(sc, f.selection());
  const HubState truth = m.grid().state_of(sc.tasks[0]);
  ProductBelief belief(m);
  Rng rng(3);
  for (int t = 0; t < warmup_steps; ++t) {
    const int a = static_cast<int>(rng.below(static_cast<std::uint64_t>(m.num_actions())));
    belief.update(a, m.sample_observation(truth, a, rng));
  }
  auto policy = f.make(PolicyContext{m, 1, 0, sc.steps, nullptr, {}});
  int queries = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(policy->act(belief));
    queries += policy->inspect().tree_queries;
  }
  state.SetItemsProcessed(queries);
}

void BM_AtsSearchPrior(benchmark::State& s) { ats_search(s, "ats", 0); }
void BM_AtsSearchMidEpisode(benchmark::State& s) { ats_search(s, "ats", 100); }
void BM_AtsParticleSearchPrior(benchmark::State& s) { ats_search(s, "ats:rollout=best-arm-particle", 0); }
void BM_AtsGeneralSearchPrior(benchmark::State& s) { ats_search(s, "ats-general", 0); }
void BM_AtsPosteriorSearchPrior(benchmark::State& s) { ats_search(s, "ats-posterior:reuse=0", 0); }
void BM_AtsPosteriorSearchMidEpisode(benchmark::State& s) { ats_search(s, "ats-posterior:reuse=0", 100); }

// One myopic decision on the paper grid.
void BM_MyopicStep(benchmark::State& state) {
  const Scenario sc = load_preset("paper-recommendation");
  const PolicyFactory f(parse_policy_spec("myopic"), sc);
  const HubModel m(sc, Selection::Specific);
  ProductBelief belief(m);
  auto policy = f.make(PolicyContext{m, 1, 0, sc.steps, nullptr, {}});
  for (auto _ : state) benchmark::DoNotOptimize(policy->act(belief));
  state.SetItemsProcessed(state.iterations());
}

// POMCP on the tiger problem (listen -1, open +10 / -100, accuracy 0.85,
// gamma 0.95) with random rollouts, one search of 100,000 simulations to
// depth 10, as other libraries' Tiger benchmarks run it (docs/PERFORMANCE.md
// compares with AI-Toolbox's POMCP). Items are simulations: items_per_second
// is sims/s. Arguments: the exploration constant c, and 1 for one planner
// searching again and again (as in an episode: the tree is cleared, its
// buffers kept) or 0 for a new planner per search (which also pays for
// growing the tree's vectors and first touching their pages).
void BM_TigerPomcp(benchmark::State& state) {
  const planner::Tiger tiger;
  planner::PomcpowOptions o = planner::pomcp_options();
  o.tree_queries = 100'000;
  o.max_depth = 10;
  o.ucb_c = static_cast<double>(state.range(0));
  o.seed = 1;
  const bool reuse_planner = state.range(1) == 1;
  planner::RandomRolloutLeaf<planner::Tiger> rollout(tiger);
  auto planner = std::make_unique<planner::Pomcpow<planner::Tiger>>(tiger, o);
  std::uint64_t seed = 1;
  long long sims = 0;
  for (auto _ : state) {
    if (!reuse_planner) {
      o.seed = ++seed;
      planner = std::make_unique<planner::Pomcpow<planner::Tiger>>(tiger, o);
    }
    benchmark::DoNotOptimize(planner->plan([](Rng& rng) { return static_cast<int>(rng.below(2)); }, rollout));
    sims += planner->summary().queries;
  }
  state.SetItemsProcessed(sims);
}

// The scale sweep of issue 9: grids from 3 items x 3 levels x 3 arms at
// resolution 2 to 6 x 5 x 8 at resolution 4 (0-3), then 7 and 8 items (4, 5:
// where the fast policies pass 0.1 s per step), and 6: issue 23's goal, 10^5
// utility vectors (5 items x 10 levels, 8 arms at resolution 4: 70
// distributions) (two teachers, state 1), one
// policy stepping an episode of the scenario's 30 steps. The second argument
// varies the HUB: 0 as above, 1 the agent chooses the pairs it asks
// (query_choice "agent"), 2 both betas hidden among {0.5, 5} (4x the
// hypotheses). Each iteration is one step (decision, world, belief update),
// so the time is per step; the counters give the heap in use at the end
// (glibc's mallinfo2: everything the run holds), for planners per
// observation node of the last tree, and model_ms, the cost model's time per
// step (policy/step_work.h: what `hublab validate -p` prints), to read beside
// the measured one.
Scenario sweep_grid(int index, int variant) {
  static const int grids[][4] = {{3, 3, 3, 2}, {4, 3, 4, 3}, {5, 4, 5, 3}, {6, 5, 8, 4}, {7, 5, 8, 4}, {8, 5, 8, 4}, {5, 10, 8, 4}};
  const int* g = grids[index];
  nlohmann::json doc = {{"teachers", {{{"name", "noisy"}, {"beta", 0.5}, {"cost", 0.1}}, {{"name", "expert"}, {"beta", 5.0}, {"cost", 0.5}}}},
                        {"steps", 30}};
  // "i0", "a3": snprintf, since GCC 12 warns falsely (-Wrestrict) on "i" + std::to_string(i).
  const auto numbered = [](char prefix, int i) {
    char name[16];
    std::snprintf(name, sizeof name, "%c%d", prefix, i);
    return std::string(name);
  };
  for (int i = 0; i < g[0]; ++i) doc["items"].push_back(numbered('i', i));
  for (int k = 0; k < g[2]; ++k) doc["arms"].push_back(numbered('a', k));
  for (int l = 0; l < g[1]; ++l) doc["grid"]["utility_levels"].push_back(l);
  doc["grid"]["arm_resolution"] = g[3];
  if (variant == 1) doc["query_choice"] = "agent";
  if (variant == 2)
    for (auto& t : doc["teachers"]) t["beta_candidates"] = {0.5, 5.0};
  return scenario_from_json(doc);
}

void scale_sweep(benchmark::State& state, const char* policy) {
  const Scenario sc = sweep_grid(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const PolicyFactory f(parse_policy_spec(policy), sc);
  const auto m = std::make_shared<const HubModel>(sc, f.selection());
  const Task task = select_tasks(sc, {"1"}).front();
  std::unique_ptr<Episode> episode;
  int run = 0;
  for (auto _ : state) {
    if (!episode || episode->done()) {
      state.PauseTiming();
      episode = std::make_unique<Episode>(m, f, task, 1, run++, sc.steps);
      state.ResumeTiming();
    }
    episode->step();
  }
  const struct mallinfo2 heap = mallinfo2();
  const double bytes = static_cast<double>(heap.uordblks + heap.hblkhd);
  const std::size_t nodes = episode ? episode->inspect().observation_nodes : 0;
  state.counters["heap_MiB"] = bytes / (1024.0 * 1024.0);
  state.counters["model_ms"] = 1e3 * estimate_step_times(sc, {&f}).policies.front().seconds;
  if (nodes > 0) state.counters["bytes_per_node"] = bytes / static_cast<double>(nodes);
  const GridCounts g = grid_counts(sc);
  state.SetLabel(std::to_string(static_cast<long long>(g.utility_vectors)) + " utility vectors x " +
                 std::to_string(static_cast<long long>(g.distributions)) + " distributions");
}

void BM_ScaleMyopic(benchmark::State& s) { scale_sweep(s, "myopic"); }
void BM_ScaleAts(benchmark::State& s) { scale_sweep(s, "ats"); }
void BM_ScaleAtsPosterior(benchmark::State& s) { scale_sweep(s, "ats-posterior"); }
void BM_ScaleAtsGeneral(benchmark::State& s) { scale_sweep(s, "ats-general"); }
void BM_ScaleAtsParticleRollout(benchmark::State& s) { scale_sweep(s, "ats:rollout=best-arm-particle"); }
void BM_ScaleRandom(benchmark::State& s) { scale_sweep(s, "random"); }
void BM_ScaleKg(benchmark::State& s) { scale_sweep(s, "kg"); }
void BM_ScaleIds(benchmark::State& s) { scale_sweep(s, "ids"); }
void BM_ScaleKgStar(benchmark::State& s) { scale_sweep(s, "kg:repeat=8"); }

}  // namespace

BENCHMARK(BM_ScaleMyopic)->ArgsProduct({{0, 1, 2, 3, 4, 5, 6}, {0}})->ArgsProduct({{2, 3}, {1, 2}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScaleAts)->ArgsProduct({{0, 1, 2, 3, 4, 5, 6}, {0}})->ArgsProduct({{2, 3}, {1, 2}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScaleAtsPosterior)->ArgsProduct({{0, 1, 2, 3, 4, 6}, {0}})->ArgsProduct({{2, 3}, {1, 2}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScaleAtsGeneral)->ArgsProduct({{0, 1, 2, 3, 4}, {0}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScaleAtsParticleRollout)->ArgsProduct({{0, 1, 2, 3}, {0}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScaleRandom)->ArgsProduct({{0, 1, 2, 3, 4, 5}, {0}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScaleKg)->ArgsProduct({{0, 1, 2, 3, 4}, {0}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScaleKgStar)->ArgsProduct({{0, 1, 2, 3}, {0}})->ArgsProduct({{0, 1, 2, 3}, {2}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScaleIds)->ArgsProduct({{0, 1, 2, 3}, {0}})->ArgsProduct({{0, 1, 2}, {2}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TigerPomcp)->ArgsProduct({{1000, 100}, {1, 0}})->ArgNames({"c", "reuse_planner"})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AtsSearchPrior)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AtsSearchMidEpisode)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AtsParticleSearchPrior)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AtsGeneralSearchPrior)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AtsPosteriorSearchPrior)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AtsPosteriorSearchMidEpisode)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MyopicStep)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BeliefUpdatePaper);
BENCHMARK(BM_BeliefUpdateLargeGrid);
BENCHMARK(BM_BestArmProbabilitiesLargeGrid)->Arg(0)->Arg(1)->ArgName("kept_order")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EpisodeRandom)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EpisodeRandomArms)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EpisodeNaive50)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EpisodeOracle)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
