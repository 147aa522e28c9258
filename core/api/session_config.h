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
//    "memory_limit_mib": 1024}             largest exact belief allowed
#pragma once

#include <cstdint>
#include <string>

#include "scenario/scenario.h"
#include "scenario/validate.h"

namespace hublab {

struct SessionConfig {
  Scenario scenario;  // validated
  Task task;
  std::string policy = "random";
  std::uint64_t seed = 1;
  int run = 0;
  int steps = 0;  // resolved: the scenario's when not given
  ValidationLimits limits;  // memory_limit_mib (1 GiB when not given): checked against the whole run's estimate
};

// The largest seed a front end may pass: every integer up to 2^53 is exact in
// a JavaScript number.
constexpr std::uint64_t kMaxPortableSeed = std::uint64_t(1) << 53;

// Parses and checks a configuration (malformed JSON, a wrong type, an unknown
// key, a value out of range, an invalid scenario or task): ScenarioError
// naming the field ("config.seed", "teachers[1].beta", ...). The policy
// specification is checked when the session builds its factory.
SessionConfig parse_session_config(const std::string& json_text);

}  // namespace hublab
