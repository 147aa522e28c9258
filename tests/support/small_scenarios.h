// Small scenarios shared by the suites: small enough to enumerate every joint
// state, irregular enough (unequal levels per item, a non-uniform prior and
// query profile) that a bug cannot hide behind symmetry.
#pragma once

#include "scenario/scenario.h"

namespace hublab::testing {

// 3 items with 2, 3 and 2 utility levels (12 utility vectors), 2 arms at
// resolution 2 (6 distributions each): 432 joint states. Teachers of beta 0.7,
// 2 and 0 with costs 0.1, 0.5 and 0.
Scenario irregular_scenario();

// The same grid with a uniform prior and profile.
Scenario uniform_scenario();

// `scenario` with the agent choosing each query's pair (query_choice "agent").
Scenario with_agent_choice(Scenario scenario);

// irregular_scenario() with two teachers of unknown rationality: t1's beta is
// one of {0, 0.7, 3} (prior 1:2:1, truly 0.7), t0's one of {0, 5} (uniform,
// truly 0); t2's stays known (2). 12 x 3 x 2 = 72 utility hypotheses, 2,592
// joint states.
Scenario hidden_beta_scenario();

// hidden_beta_scenario with t0's candidates {0, 2, 5} (2 is t2's known beta)
// and prior.betas "distinct": of the 9 profiles of (t1, t0) five are allowed,
// (0, 5), (0.7, 0), (0.7, 5), (3, 0), (3, 5), with weights 1, 2, 2, 1, 1.
Scenario distinct_beta_scenario();

}  // namespace hublab::testing
