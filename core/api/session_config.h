// What a front end (the web page, the wasm module, a script) says to open an
// episode, as one JSON object, so that every field is checked in one place
// and every error names its field:
//
//   {"scenario": "paper-recommendation"   a preset's name, or a scenario
//                                          object (docs/SCENARIO_FORMAT.md)
//    "task": "1217",                       a task name or 1-based state index
//                                          (default: the scenario's first task)
//    "policy": "ats:queries=500",          a policy specification
//    "seed": 1, "run": 0,                  master seed (integer in [0, 2^53])
//                                          and run index: with the task they
//                                          fix the episode
//    "steps": 1000,                        default: the scenario's
//    "memory_limit_mib": 1024}             the run's memory estimate must fit
//                                          (default: ValidationLimits::kBrowserMemoryBytes)
//
// It is an EpisodeRequest (experiment/open_episode.h) written as JSON.
#pragma once

#include <cstdint>
#include <string>

#include "experiment/open_episode.h"

namespace hublab {

// The largest seed a front end may pass: every integer up to 2^53 is exact in
// a JavaScript number.
constexpr std::uint64_t kMaxPortableSeed = std::uint64_t(1) << 53;

// Parses and checks a configuration (malformed JSON, a wrong type, an unknown
// key, a value out of range, an invalid scenario): ScenarioError naming the
// field ("config.seed", "teachers[1].beta", ...). The task and the policy
// specification are checked when the episode opens (open_episode).
EpisodeRequest parse_session_config(const std::string& json_text);

}  // namespace hublab
