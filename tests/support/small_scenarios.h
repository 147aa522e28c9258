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

}  // namespace hublab::testing
