#include "model/environment.h"

namespace hublab {

StepOutcome Environment::step(int action) {
  model_.check_action(action, "action");
  StepOutcome out;
  out.observation = model_.sample_observation(truth_, action, rng_);
  out.expected_reward = model_.step_reward(truth_, action, out.observation);
  out.reward = model_.is_arm(action) ? model_.grid().utilities()(truth_.utility, out.observation.item) : out.expected_reward;
  return out;
}

}  // namespace hublab
