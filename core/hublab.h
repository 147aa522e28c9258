// hublab, all of it in one include: #include <hublab/hublab.h>.
//
// Where to start:
//   scenario/scenario.h        a HUB as data (or scenario/scenario_json.h, presets.h)
//   experiment/open_episode.h  open_episode: an episode from a scenario, task, policy and seed
//   experiment/episode.h       Episode: a policy in a simulated world, step by step
//   experiment/series.h        every per-step series, declared once (traces, sessions, the web)
//   experiment/metrics.h       every per-episode metric of a summary, declared once
//   registry/policy_registry.h PolicyFactory: any policy by its specification ("ats-posterior:queries=500")
//   belief/product_belief.h    the exact posterior; belief/belief_summary.h what to print of it
//   api/episode_session.h      the front ends' API (JSON configuration, named series)
//   planner/pomcpow.h          POMCPOW for any generative POMDP (its tree: planner/search_tree.h,
//                              backups: planner/backups.h, leaf estimators: planner/leaf_estimator.h)
//   planner/leaf_estimators.h  stock leaf values (zero, random rollout, value function), POMCP settings
#pragma once

#include "api/catalog.h"
#include "api/episode_session.h"
#include "api/session_config.h"
#include "api/version.h"
#include "belief/belief_summary.h"
#include "belief/particle_belief.h"
#include "belief/product_belief.h"
#include "estimation/query_bounds.h"
#include "estimation/rationality.h"
#include "experiment/episode.h"
#include "experiment/metrics.h"
#include "experiment/open_episode.h"
#include "experiment/plan.h"
#include "experiment/rationality_study.h"
#include "experiment/record_json.h"
#include "experiment/run_memory.h"
#include "experiment/series.h"
#include "experiment/suites.h"
#include "experiment/summary.h"
#include "experiment/trace.h"
#include "model/hub_model.h"
#include "planner/leaf_estimators.h"
#include "planner/pomcpow.h"
#include "registry/policy_registry.h"
#include "scenario/presets.h"
#include "scenario/scenario.h"
#include "scenario/scenario_error.h"
#include "scenario/scenario_json.h"
#include "scenario/scenario_source.h"
#include "scenario/task_select.h"
#include "scenario/validate.h"
